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

rng: 18331584085101671605 12202520286861653332 11270935073203004268 3261920756495040287 3108803153153288840 15454634091054566885 17592739028214882622 15059227331040150983 12763389335680873619 17216465560039180677 14695434758218739757 17879460313271098603 6591603583634217197 4739300000889895777 3637186803604633902 17541988100088376325 16431851043609227604 83367807605808774 16450602904005484242 13651547204999041267 11824153970638380898 13854635606532331553 18442207818427941472 14804010853499715711 17211987072429091905 3766081842414057966 4960127194536870067 16654162303811010539 4639483117895687217 10783730583137497891 13585892218117936585 5319293287951757023 1830155155558307919 8943364268595153651 15906085680404085672 4068652227982940582 11525681520979948143 12959759404991790400 9459990765560835495 7264242769276993299 2360601821514859667 2960609572340530267 3622518725954045338 15470031632747336100 11543799480837509056 14787133409047331630 10580122358328843586 992920635222874166 15425700216757971857 13236094059332890260 2715617820510654142 4329003793631250329 8494494629026562842 5878463173547180340 2172446140020569268 11990945218083800654 18348277520315203906 3533220758166995634 17264086925531660383 3752549890320665616 7336900739589216648 13017473859817380557 11497842740176818896 941690654881800087 12021613173200511104 10206615958583206592 5443965263195457856 15309364727066639141 4428919487935386392 11264859744269915420 11782887380995184286 11184980224180495342 16375925039085245844 10531211554381411352 10660570452094198014 17906610391709777222 12425120511566181317 14075930372397196385 5342231045431894499 3759195659027791777 3032970201476747567 2270085800905467462 5651802461154036501 16794555639823292575 17323159921008096425 4011132498139250007 8951654268119871472 17770089755051450083 4944580334991237834 7410120300576404199 13058145769740232766 3637130833222962876 6962460166486064221 2426577463838759213 1025839538441180064 13055856578658983625 13358161823391552142 199171227142870072 10826700020057344954 2888170674455586165 7942585805296126807 7888308364575005834 5435336223105842607 9481212411358350035 5526884566889490383 11952163791478209029 722899331545909851 1942267114448073301 10374188176475053512 4141699160532819029 4965338257143504938 10878926950400508606 405426671429678427 3360257416288873277 12663173841956459726 14025090755280223073 12119979861360954369 16955179866098145363 10953570957236136815 8626264905932121141 17374642108042521603 13603212015907367239 5163651836070686196 15392226115373961063 1064881559923123238 12632238547357585349 13192660248640593560 9073372257422971029 1366168262188537437 7960753762060486923 6066956138494116934 9646136549480057331 17463939258772631229 7419773903782324619 8664678467880592812 9905830701899374040 12336214876924191590 14195805781369553608 7544655105325178610 7114753933442223783 17604603255687973821 4976276531918436385 17485505626340098641 8537079894866242945 11898710174993832560 11429855515194383362 10623798003065043596 9608111790639906034 12827465141053370195 7842323814367027670 16295075120747008668 11326643284042330787 5452827052652812725 17126956803790375691 14171894009794443744 9940064569453112675 1491180027733489686 15524848197370576557 18047862365181656721 3307423323610888518 2351795564272246538 96950648336344041 3602893528356329093 15370645487291720029 3359722198740674831 2482590001526602468 10051596607469002325 4918733106293197696 3400610544441915313 15984044916342594391 9030582505426400933 17996768096315636078 188845690813072648 14014701632850001879 15359507232415166887 16701631937376995697 966902752802436223 5000421471707647868 15678805435902712050 11688032254224204382 8694028787944697926 12584766713021652976 2503946117647268684 2223606161833828877 12177727349291030975 12907843863065000448 13753811068158370160 13748735224185101466 5517221933326375143 7381216561344827669 8294567309215925626 744397424078257631 2394549007111294774 11941641853913923153 1151226762597012340 16924591141554415623 898040018370115211 6260867084010490340 4186095079047838831 8637243042489721306 8803881701802932181 14604811508436133491 17908360801526916962 14976325102626975577 6267450601935469581 6591112625965836191 17234436916117927170 4288047382361707829 10382059506373208891 7127763583984553936 8822209084527366891 3910518805529968035 36782640378612461 1593993711760248550 1256008343225368628 844171024807879085 12998366835824261590 6311307716426638967 4122114444115132116 13031260993269480489 10143866798301950358 6969355693379516767 9070961516476925523 10298229945546000375 10715434826625408423 5585201287651608947 14392505875826299162 9453121362995822209 8966692372493741997 16390724706409858234 9000990431133725479 516908203251709375 1584509490320454968 1266533570816848367 12569787303004595911 12389498079060411655 8440767801151705698 1441081359456861220 438753574533162540 14270135949810988224 5490436425037626335 5521471194027313536 13418986607662615088 14359050260809530065 18328907024652917602 15844759115642603942 13282856460873985208 12135052792736094676 12111608032743901599 10737149553342571889 13641917352266677572 4348964892977051303 3792439629624936529 9760817772427085805 4568560982389556447 13560881710776633128 15674793352982431475 5731548473698031242 1552787520234439726 8599553751136881233 15914234944646262952 7977977581439153421 615736151594289029 12983152724175549516 17752140127885398638 15134353596024749575 17411784872035857693 18008159073631441378 11248383269106017379 10099984219351232571 14444627852361102928 5443947070804954383 13884722433687888587 7397325548054616965 6431419330814752076 6822546461995705910 15167555932327678020 14946937054975738555 17969065179908679037 15176049759086593202 18255557754331015829 17201483804930834519 5985813981492180443 16948123425738055767 11101866302904249404 6589022713484885890 8067158841494344250 17362975613250191230 416057718425961352 6672137203478238922 13714576940195749092 12285550055516781157 14612193840900024654 8158346499539845500 5295407155824796684 9111835733865792209 11273770412462511240 5948033188256804516 6025944843003313436 14613723542041727373 3005969495268529267 2787259684750994699 16896613196317975956 13824556157770190853 6084383745289552990 6891920136407131681 18338909475451238260 11976227835547448860 7028537918924136225 4368941153353618095 12242719792676120084 7163019748803661520 250
next_genome_id: 10100
next_species_id: 30
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 11, 18], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 8, 12], [3, 10, 16], [4, 5, 4], [4, 6, 9], [4, 9, 14], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 6, 19]]
  splits: [[0, 6, 11], [1, 6, 7], [3, 5, 8], [3, 6, 10], [4, 5, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8836554022038066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4634798530993407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.188513730890239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2645558845790418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2714378995669251, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8637644908974833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08297580816698005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7867254598413986, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.421124194075055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.173610959310684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.036987698019562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22053718344111584, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5167957536225629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8637644908974833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9055603665645839, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5529787762008611, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9491450008709799, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.471520108591271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2986744739567877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405221263972671, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.053579947566083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.794404264906796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43340522210386234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5342710315383106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28359012133125994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2020010823419385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0595615097887188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.078772072364603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4476094294258442, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.034139437255193, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7947275640261467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.88634957775382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19538402659218085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16759439703456733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4805812321653674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.173610959310684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19149035654686386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22053718344111584, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9522916483262663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0104019881100632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38362429412966637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5591105871457491, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.443070870904149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5668172987987098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7968335050556343, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.070972643995024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7302139384443165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6175943913840125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6905516783182548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.123817193767194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6136345849491467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9363239181759102, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0939486538909824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0445678187613576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2314617607713307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.559446575754365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11813252014885833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.705554084481043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266705886796733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12270282252030962, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9653573952347163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3169089733301018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5342710315383106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2408057225171319, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.13216092627699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.957474145102379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.092819369983996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04422139642645126, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.034139437255193, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2000962349681188, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7132944424225873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.188513730890239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3216720502230349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5619357319625962, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5652305590062771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7145925084750124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1762268120726607, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5966246540296989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9664056722951311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6162606842886078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.515207542217228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266705886796733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22053718344111584, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8836554022038066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08120717262441662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2786856412828094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39028368897546484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.917531439792751, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48995328471386085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7510698685788204, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7947275640261467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19538402659218085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3487267998270703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2020010823419385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5070721262141674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.078772072364603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19149035654686386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4245929551161844, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.696592023032279, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.249285893320026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.758473353149699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28359012133125994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5475181432810057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.1989633080696835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16321360167125432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9522916483262663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7246823503682367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9686828292463824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2946634708851583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.394430665837522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2986744739567877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7510698685788204, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5652305590062771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.959411438759177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5232054154888046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2841643707235371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.533992803485214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.098963955379056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2645558845790418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5489180653232586, enabled: true}
  - id: 10016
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7123862750952756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0104019881100632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2950142955082117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6436394548697999, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.188513730890239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2645558845790418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.152208410729295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3752980863328279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7152698718840333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7132944424225873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7992553237518285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2986744739567877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34109037294496647, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1128818476335045, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.447295659719083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2645558845790418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0569813244912805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19538402659218085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28359012133125994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2020010823419385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5070721262141674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.078772072364603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18977994780550056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5430313495724315, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2021166904577765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8688148877387635, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.511266746435253, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36263911454878034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.2866237033247225, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2986744739567877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405221263972671, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6221788295568282, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0104019881100632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3169089733301018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5342710315383106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08632366286005527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3614993771445596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.357484201893565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1910239118974551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7968335050556343, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2901488465982798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.484729118633572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6175943913840125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20921124481400855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.173610959310684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11218598935681645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9992763636293646, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5652305590062771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4328982568241764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.705554084481043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.036987698019562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22053718344111584, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9522916483262663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08120717262441662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.701160294767762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7132944424225873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9474089454440664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5003840608564223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7510698685788204, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1084284471696733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.025092544542589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.014106200745111819, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9664056722951311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.629427708217742, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.447295659719083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7224251959562775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5481805189482837, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9522916483262663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3752980863328279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5232054154888046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2841643707235371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4522328872512159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.561280537708121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.374691088064535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5489180653232586, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9522916483262663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.656392246977347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6141830848770794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2950142955082117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10301676949150707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3614993771445596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9474089454440664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5668172987987098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7968335050556343, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.220610191951423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7093397221107516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6322717977833043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2841643707235371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1007819983055258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.173610959310684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21038279801455406, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22053718344111584, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1084284471696733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6397311732990545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0011604383318665479, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9664056722951311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.092819369983996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1910239118974551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1743796642666058, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1084284471696733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.987997696387451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6175943913840125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2521064193950297, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0846502454998936, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3776921720350127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.123817193767194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7224251959562775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1399921490462925, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.694058629550542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3169089733301018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.951963659566582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4980245513293093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7691889533215089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.173610959310684, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1910239118974551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1084284471696733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0581117046589088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.015133579906068922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.320443150930663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.705554084481043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.356919564766236, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8266622868276279, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.590255123139538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7302139384443165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6175943913840125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26065369412207284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7573186285463392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36263911454878034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.865356184158271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9575589227378261, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405221263972671, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9462620135114976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.951963659566582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4980245513293093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0531872700791358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.5865342902650985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.155389234822056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5167957536225629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.484729118633572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6322717977833043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2841643707235371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6853222285385038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.865356184158271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5673540217957808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3957721380194304, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7123862750952756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4184120816265673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6549622418328156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2950142955082117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10301676949150707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3614993771445596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.357484201893565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5668172987987098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7968335050556343, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8836554022038066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2733061930153655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35422065619953236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4634798530993407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.7675184829331405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8123012525957506, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8836554022038066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8810822526663664, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19538402659218085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28359012133125994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3124020241820331, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5070721262141674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.188513730890239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19149035654686386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32804458268536024, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7123862750952756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.403897373596863, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.170267861917976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.357484201893565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7224251959562775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7650263171095173, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7302139384443165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9275732192737361, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6905516783182548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.357484201893565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2000874174037114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7848244154452358, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5591020740128363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8637644908974833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08297580816698005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3487037195620521, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7444431652030035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36263911454878034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.865356184158271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5673540217957808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405221263972671, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5167957536225629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.951963659566582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4980245513293093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36263911454878034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.865356184158271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5673540217957808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405221263972671, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.082421970025825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3161590498348885, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08120717262441662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.701160294767762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9664056722951311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5590890082813433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9474089454440664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7224251959562775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405898850813839, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5652305590062771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4299211341943527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5232054154888046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.126338410451814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6123631833228736, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.561280537708121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7266705886796733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5489180653232586, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8836554022038066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0585175478850901, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.447295659719083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7224251959562775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1084284471696733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6397311732990545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9664056722951311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.447295659719083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7224251959562775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12270282252030962, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7947275640261467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.214278276262629, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19538402659218085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28359012133125994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2020010823419385, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5070721262141674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.078772072364603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19149035654686386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1621311537933114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7145925084750124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0329069886008813, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7020041541665343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.35422065619953236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2160696017352053, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.589883567097953, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.155389234822056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9522916483262663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.484729118633572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6322717977833043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2841643707235371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6588080324548582, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.460119751662116, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47949701530727207, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7510698685788204, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.694058629550542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.129470467544388, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6322717977833043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2841643707235371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4980245513293093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0531872700791358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.1116131415599915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11218598935681645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4938254301983873, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5167957536225629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9134796114273132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36263911454878034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.865356184158271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5673540217957808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405221263972671, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1084284471696733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8637644908974833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6397311732990545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08297580816698005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7573186285463392, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4812260155324962, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.865356184158271, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7224251959562775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32121844521483295, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1084284471696733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6175943913840125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9664056722951311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.705554084481043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.516736262974963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.034801886886113076, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2901488465982798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08120717262441662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6322717977833043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2841643707235371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.020071434307366576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9474089454440664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11218598935681645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7510698685788204, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7947275640261467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6175943913840125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19538402659218085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28359012133125994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.037039272160106274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.705554084481043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19149035654686386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22053718344111584, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9522916483262663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08120717262441662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2429870805719387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8506310826057468, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10549563755897173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9474089454440664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48995328471386085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8929289755052279, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9522916483262663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9576808649704764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2437967550118225, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.701160294767762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7720363690893264, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9474089454440664, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2986744739567877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6182698851359265, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8836554022038066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.182932341283472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2516871220304002, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4634798530993407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.188513730890239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2645558845790418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3957449901648307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.526901126487794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6175943913840125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.797007411905805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2841643707235371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.705554084481043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2645558845790418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22053718344111584, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.694058629550542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8637644908974833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3654520617777852, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8420358715409018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7444431652030035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.36263911454878034, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.933503105730541, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.401805257487391, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405221263972671, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2081669109852284, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7145925084750124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6322717977833043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2841643707235371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5327289286705101, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.506631107449958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.092819369983996, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1910239118974551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22053718344111584, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.566161162235118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7302139384443165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6175943913840125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6322717977833043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17570614521034209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.509466597191289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.036987698019562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22053718344111584, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1084284471696733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1681840900070548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9664056722951311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1025557543878762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07800837512810777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6843551746780021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7224251959562775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12270282252030962, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28583483643001206, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.701160294767762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12129539600786021, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7132944424225873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.188513730890239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48995328471386085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2901488465982798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8637644908974833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.491029454408773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6322717977833043, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2841643707235371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7444431652030035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.033807598252508564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.280251835450092, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11218598935681645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7405221263972671, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7787979809508612, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6175943913840125, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06347792281177878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6905516783182548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.188513730890239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5239223166174254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9363239181759102, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9522916483262663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3752980863328279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4784968594586121, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.638773276260058, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7132944424225873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.155467876378107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2986744739567877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3168361435017002, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7123862750952756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0104019881100632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9055603665645839, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10301676949150707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3614993771445596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7132944424225873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.567545213720824, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2986744739567877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7510698685788204, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.566161162235118, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08120717262441662, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9418730605234458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4871863180970952, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7132944424225873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.179253809437171, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5239223166174254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9363239181759102, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.694058629550542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.683824731483884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42633164157902836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.951963659566582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15817155448192832, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9071940138827201, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.465790944630659, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7224251959562775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5009886004355696, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.058587308663324206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4634798530993407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.4685258414394955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2645558845790418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5382857403417075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2462974785454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.004392368070464947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641363889267804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.03891825201822, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4028370702970301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.73588038621865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4314739738882997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22989785936563972, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2819357027266067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37416897644087893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0704535398075739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.275371962186175, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7876859055227391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.069886179883165, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3432687715773723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9959836097046372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37416897644087893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641363889267804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.275371962186175, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07485116002946357, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6357730292025283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5382857403417075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1547993388115574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8597861676390064, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.74447650164647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43206363848278917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641363889267804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.29450536527987, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3492792672573566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2462974785454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.004392368070464947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.659469879856127, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.03891825201822, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5776737503807787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4874406587971168, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5522278588208551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4947712778108819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3413875435968399, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5046832764043707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43206363848278917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641363889267804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.011817293669579, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8692863486500593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7393890446893061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26116256628999795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.274704810172318, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37416897644087893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.061474063772004595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.275371962186175, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4261462558405771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26116256628999795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1497857685060806, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3432687715773723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43206363848278917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641363889267804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.011817293669579, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17746050904226535, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5960721574032635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.157656258304903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7868352663227796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.275371962186175, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.010788091369287711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1547993388115574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6371873795770131, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0704535398075739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.275371962186175, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4314739738882997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.892766471528152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41380629494838417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0704535398075739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6126366668020036, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.731605842401677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7876859055227391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5452493256325837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.027509602874397895, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3432687715773723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43206363848278917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641363889267804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.275371962186175, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.160293096674503, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1511416743755634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7823041974445569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5452493256325837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43206363848278917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8037706010219008, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08454545273806513, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6610609503631428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8635795616367365, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25613617658444815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5435531900462534, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.770493887235099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8239380699445549, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2156830809507706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0704535398075739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.275371962186175, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7541904655577025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7191381202409778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7488897454286957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.138053802335472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.023482207574701652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37416897644087893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5126692873074334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4128100003704502, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6357730292025283, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5382857403417075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1547993388115574, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47360812934590507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34653179063688166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4506068546727588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4064192813866623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13782649054055574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.03891825201822, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5382857403417075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15362157365683207, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3422998238921839, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.776492623207484, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4314739738882997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3432687715773723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43206363848278917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0704535398075739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.011817293669579, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1400155863646166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6517739941821379, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29103048170354695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4991479215886751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.770493887235099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2156830809507706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0704535398075739, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8788027891509615, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0783097495987577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2965944982980506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06577905157725134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2459102476416937, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2731703184328452, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6388253712557651, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9021090506627616, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9545169317493384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16882697661799778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.245888469386982, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8528222298510332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.37416897644087893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7868352663227796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.275371962186175, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4314739738882997, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12650650788644163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4771465252688407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2156830809507706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8347756211645336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.275371962186175, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7493115513597821, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7876859055227391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.778996663028441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6782354454272845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4633361897861326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641363889267804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.011817293669579, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7937068284768811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5452493256325837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.770493887235099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2156830809507706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641363889267804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.011817293669579, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5382857403417075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6972240892993804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5646150398978489, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7394250491274499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43206363848278917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9003042820626358, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.03891825201822, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7000347487555096, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26116256628999795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5676395267247574, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7592365496912568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8031124018510523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641363889267804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4164713042401695, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9889436939508136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7191381202409778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7876859055227391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5452493256325837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6464983732877353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1808346608666003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43206363848278917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5578287939151486, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4128100003704502, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6463606670866401, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6669839524561305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5382857403417075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2462974785454866, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.004392368070464947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641363889267804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.398911479569204, enabled: true}
species:
  - id: 0
    best_fitness: 18.517590442379824
    last_improved: 75
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071]
    representative:
      id: 9915
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7761976364166896, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2186847655560148, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9768300400691116, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.2020010823419385, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4634798530993407, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -5.188513730890239, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9741609192812758, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5495397436931209, enabled: true}
  - id: 29
    best_fitness: 12.669900285405655
    last_improved: 98
    created: 94
    members: [10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9974
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4572910375789446, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9313313809490333, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.05160192721542778, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.841681799335797, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.09935018292788261, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.6947381609679422, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.2608653777886594, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.1175382709019902, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.7474158053418796, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4428111089791493, enabled: true}
champion:
  fitness: 18.517590442379824
  generation: 73
  genome:
    id: 7387
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8836554022038066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7126170991952447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4334578887216562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19487725968475203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4965766130906579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5000768630695918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4634798530993407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.188513730890239, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2645558845790418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8139772024179741, enabled: true}
history:
  - [0, 4.818979867733136, 0.09049069830213707, 0.5328428018764809, 0, 97, 1, 6, 10, 0]
  - [1, 4.818979867733136, 0.09534048703481943, 0.5140992198524487, 0, 100, 1, 6, 10, 0]
  - [2, 12.88981045071255, 0.44949103394996526, 1.5664465695828884, 0, 270, 1, 6, 10, 0]
  - [3, 12.88981045071255, 0.9468065273538019, 2.007501338529142, 0, 300, 1, 6, 10, 0]
  - [4, 12.88981045071255, 1.4659770363577804, 2.3925778251593104, 0, 400, 1, 6, 10, 0]
  - [5, 12.88981045071255, 1.369101394772913, 2.2163917652529084, 0, 500, 1, 6, 10, 0]
  - [6, 12.88981045071255, 1.6220100054208744, 2.048430521073566, 0, 600, 1, 6, 10, 0]
  - [7, 13.266338646517903, 1.9887584130698222, 2.826882984626997, 0, 732, 2, 6, 10, 0]
  - [8, 13.266338646517903, 2.0086551201106304, 2.386020787073903, 0, 800, 2, 6, 10, 0]
  - [9, 13.266338646517903, 2.639941145373921, 2.8103169519968896, 0, 900, 3, 6, 10, 0]
  - [10, 13.266338646517903, 2.48752887449536, 2.512855940623614, 0, 1000, 2, 6, 10, 0]
  - [11, 13.266338646517903, 2.422825722800177, 2.8300635375007333, 0, 1100, 4, 6, 10, 0]
  - [12, 13.266338646517903, 2.76492603362948, 2.8924281701105095, 0, 1200, 4, 6, 10, 0]
  - [13, 13.266338646517903, 1.65461148936146, 2.532796409630516, 0, 1300, 3, 6, 10, 0]
  - [14, 13.266338646517903, 2.3703739273430022, 2.942942297128757, 0, 1433, 3, 6, 10, 0]
  - [15, 13.266338646517903, 2.5164743319034066, 2.977463780016439, 0, 1529, 3, 6, 10.01, 0.01]
  - [16, 13.266338646517903, 2.1186130227956954, 2.6279203821214927, 0, 1639, 4, 6, 10, 0]
  - [17, 13.266338646517903, 2.190919174005869, 2.9525207524976946, 0, 1725, 4, 6, 10, 0]
  - [18, 13.266338646517903, 2.0877534832174702, 2.5541805438011176, 0, 1825, 6, 6, 10, 0]
  - [19, 13.911323437858915, 3.2350944212712585, 3.7823846607138987, 0, 1991, 5, 6, 10, 0]
  - [20, 13.911323437858915, 3.739283856713115, 4.188110035564132, 0, 2021, 2, 6, 10, 0]
  - [21, 13.911323437858915, 3.296487501464712, 3.9609713215979547, 0, 2160, 3, 6, 10, 0]
  - [22, 13.911323437858915, 4.862782319170436, 4.024345540118601, 0, 2200, 3, 6, 10, 0]
  - [23, 15.187729696254943, 4.085532240146365, 4.140008710009737, 0, 2351, 2, 6, 10, 0]
  - [24, 15.251489956861429, 3.4910779828813814, 4.1842975880098825, 0, 2452, 2, 6, 10, 0]
  - [25, 15.251489956861429, 4.011997159557218, 4.319647543495649, 0, 2536, 3, 6, 10, 0]
  - [26, 15.484330549073963, 3.623184836492892, 4.543370762758991, 0, 2670, 2, 6, 10, 0]
  - [27, 16.213843103194087, 4.519808207064087, 4.469662038006421, 0, 2723, 3, 6, 10, 0]
  - [28, 16.213843103194087, 3.821080376627844, 4.15853689369895, 0, 2800, 2, 6, 10, 0]
  - [29, 16.213843103194087, 3.9311195355815927, 4.39324514546285, 0, 2900, 4, 6, 10, 0]
  - [30, 16.213843103194087, 2.937725284279529, 3.7457618911582973, 0, 3000, 3, 6, 10, 0]
  - [31, 16.213843103194087, 3.288280097021634, 3.8225000063576697, 0, 3100, 2, 6, 10, 0]
  - [32, 17.44091723192993, 4.247510592042753, 4.540163822337895, 0, 3211, 2, 6, 10, 0]
  - [33, 17.44091723192993, 4.475213726249018, 4.648458398877382, 0, 3300, 2, 6, 10, 0]
  - [34, 17.44091723192993, 4.204304238650769, 4.507330515414261, 0, 3400, 2, 6, 10, 0]
  - [35, 17.44091723192993, 3.5256749818800626, 4.353538050021732, 0, 3500, 2, 6, 10, 0]
  - [36, 17.44091723192993, 4.7024270257057585, 5.150024605711062, 0, 3600, 2, 6, 10, 0]
  - [37, 17.44091723192993, 4.325262661121781, 4.645699847449265, 0, 3700, 2, 6, 10, 0]
  - [38, 17.44091723192993, 4.16546229002371, 4.704349731892997, 0, 3800, 2, 6, 10, 0]
  - [39, 17.44091723192993, 3.822678265720272, 4.122184779711238, 0, 3900, 2, 6, 10, 0]
  - [40, 17.74405570626482, 4.521402078852504, 5.005746875716604, 0, 4026, 2, 6, 10, 0]
  - [41, 17.74405570626482, 3.9214546902866823, 4.751273197875682, 0, 4100, 2, 6, 10.01, 0.01]
  - [42, 17.74405570626482, 4.911565509849073, 4.79836498923974, 0, 4200, 1, 6, 10, 0]
  - [43, 17.74405570626482, 5.07405451580271, 4.995083532013249, 0, 4300, 1, 6, 10, 0]
  - [44, 17.74405570626482, 5.609126419637875, 5.030725413057316, 0, 4400, 1, 6, 10, 0]
  - [45, 17.74405570626482, 4.900305781587279, 5.367795521926384, 0, 4500, 1, 6, 10, 0]
  - [46, 17.74405570626482, 4.319358415601757, 4.920339459701213, 0, 4600, 2, 6, 10, 0]
  - [47, 17.74405570626482, 3.210607137922727, 4.273406270486603, 0, 4700, 2, 6, 10, 0]
  - [48, 17.74405570626482, 3.876155957701134, 4.544948523371722, 0, 4800, 2, 6, 10, 0]
  - [49, 17.74405570626482, 4.867421427546813, 5.024615148471844, 0, 4900, 2, 6, 10, 0]
  - [50, 17.74405570626482, 4.975182517668635, 5.079628656288094, 0, 5000, 2, 6, 10, 0]
  - [51, 17.74405570626482, 5.502542272415209, 5.166672773062197, 0, 5100, 2, 6, 10.01, 0.01]
  - [52, 17.74405570626482, 4.304237916098616, 5.0218758234869, 0, 5200, 2, 6, 10, 0]
  - [53, 17.74405570626482, 4.103760368700763, 4.792106272839429, 0, 5300, 2, 6, 10, 0]
  - [54, 17.74405570626482, 3.9561631089892275, 4.381279370189748, 0, 5400, 2, 6, 10, 0]
  - [55, 17.74405570626482, 3.9348955436853648, 4.528074250798755, 0, 5500, 3, 6, 10, 0]
  - [56, 17.74405570626482, 3.6801192547162036, 4.371017786372357, 0, 5600, 2, 6, 10, 0]
  - [57, 17.74405570626482, 3.2971599936333225, 4.095853318537312, 0, 5700, 3, 6, 10, 0]
  - [58, 18.48446945820228, 6.074144129138399, 5.802766285268137, 0, 5866, 2, 6, 10, 0]
  - [59, 18.48446945820228, 4.814826538717959, 5.378314009483469, 0, 5900, 3, 6, 10, 0]
  - [60, 18.48446945820228, 4.1889155125001025, 4.386387686202927, 0, 6000, 2, 6, 10, 0]
  - [61, 18.48446945820228, 3.9904547827113763, 4.165754439281845, 0, 6100, 2, 6, 10, 0]
  - [62, 18.48446945820228, 3.835170965320767, 4.5604415021070155, 0, 6200, 2, 6, 10, 0]
  - [63, 18.48446945820228, 4.163811751447854, 4.468128448833373, 0, 6300, 2, 6, 10, 0]
  - [64, 18.48446945820228, 4.831035191487362, 4.65742890920964, 0, 6400, 2, 6, 10, 0]
  - [65, 18.48446945820228, 3.8586031603799142, 4.360169614170856, 0, 6500, 2, 6, 10, 0]
  - [66, 18.48446945820228, 2.957159152506017, 4.073107366668124, 0, 6600, 3, 6, 10, 0]
  - [67, 18.48446945820228, 2.901974265994011, 3.8970681844708257, 0, 6700, 3, 6, 10, 0]
  - [68, 18.48446945820228, 3.394355529761092, 4.228461086580171, 0, 6800, 3, 6, 10, 0]
  - [69, 18.48446945820228, 2.794232267033483, 3.9863869076324283, 0, 6900, 2, 6, 10.01, 0.01]
  - [70, 18.48446945820228, 3.0806627348608395, 3.729708583976796, 0, 7000, 2, 6, 9.97, 0]
  - [71, 18.48446945820228, 3.3871750801137837, 4.008660459368992, 0, 7100, 2, 6, 10, 0]
  - [72, 18.48446945820228, 4.848662435436172, 5.006895193233162, 0, 7227, 2, 6, 10, 0]
  - [73, 18.517590442379824, 4.65879767659562, 5.185608171158782, 0, 7387, 2, 6, 10, 0]
  - [74, 18.517590442379824, 5.082236733975611, 4.956828217218455, 0, 7400, 2, 6, 10, 0]
  - [75, 18.517590442379824, 3.8842104681420655, 4.81742353415979, 0, 7500, 1, 6, 10, 0]
  - [76, 18.517590442379824, 4.744341469251638, 5.079439934602818, 0, 7600, 1, 6, 10, 0]
  - [77, 18.517590442379824, 4.796877997979535, 5.235708612458739, 0, 7700, 1, 6, 10, 0]
  - [78, 18.517590442379824, 5.74964162253271, 5.001837635607328, 0, 7800, 1, 6, 10, 0]
  - [79, 18.517590442379824, 5.267275900420362, 4.891658279875685, 0, 7900, 1, 6, 10, 0]
  - [80, 18.517590442379824, 4.332174981597672, 5.0109388015014975, 0, 8000, 1, 6, 10, 0]
  - [81, 18.517590442379824, 5.1785619122896875, 5.089544058869882, 0, 8100, 1, 6, 10, 0]
  - [82, 18.517590442379824, 5.071485757057734, 5.005688785820102, 0, 8200, 1, 6, 10, 0]
  - [83, 18.517590442379824, 4.874361027879226, 4.962701002458607, 0, 8300, 2, 6, 10, 0]
  - [84, 18.517590442379824, 4.162360766149373, 4.721139878483957, 0, 8400, 2, 6, 10, 0]
  - [85, 18.517590442379824, 4.731800286911507, 4.816225245270985, 0, 8500, 1, 6, 10, 0]
  - [86, 18.517590442379824, 5.927551060713866, 4.975253854185289, 0, 8600, 1, 6, 10, 0]
  - [87, 18.517590442379824, 5.021832209279865, 5.000826496431869, 0, 8700, 1, 6, 10.02, 0.02]
  - [88, 18.517590442379824, 5.647757902599219, 5.202897551226955, 0, 8800, 1, 6, 10, 0]
  - [89, 18.517590442379824, 5.81287684693684, 5.3211454183582205, 0, 8900, 1, 6, 10, 0]
  - [90, 18.517590442379824, 5.202590629434224, 5.132544282065996, 0, 9000, 1, 6, 10, 0]
  - [91, 18.517590442379824, 4.846396809308986, 4.6287071900938415, 0, 9100, 1, 6, 10, 0]
  - [92, 18.517590442379824, 4.4177362101978295, 4.837048649079823, 0, 9200, 1, 6, 10, 0]
  - [93, 18.517590442379824, 4.681395391825087, 4.71637344962431, 0, 9300, 1, 6, 10, 0]
  - [94, 18.517590442379824, 4.6659371897291155, 4.970151826729097, 0, 9400, 2, 6, 10, 0]
  - [95, 18.517590442379824, 4.2218129235157305, 4.677826525369068, 0, 9500, 2, 6, 10, 0]
  - [96, 18.517590442379824, 3.20387754102949, 4.264108446252709, 0, 9600, 2, 6, 10, 0]
  - [97, 18.517590442379824, 3.999161121823261, 4.6150012815662365, 0, 9700, 2, 6, 10, 0]
  - [98, 18.517590442379824, 3.917289337763093, 4.693907547530217, 0, 9800, 2, 6, 10, 0]
  - [99, 18.517590442379824, 4.085090257193699, 4.684602882755641, 0, 9900, 2, 6, 10, 0]
# checksum 7a2208afcdbece65
