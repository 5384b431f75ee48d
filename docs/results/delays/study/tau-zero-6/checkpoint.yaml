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

rng: 12045771968664094155 11794653212585830045 16574428915401419269 1048560388718336116 16994330029556415078 1829401275523244154 4151754553480524824 1906632135302597374 657213104351078166 14397347123107720874 13495159026866753844 17353781801327350558 10825626925929663980 5175713135833308493 316747069228682593 4131421948797676241 72809899312936806 11536926748209771822 6967841818339691201 13970392249703491256 5902918324113966446 6817474166585620480 12946150641255888176 2811388679440182484 8027446141153019712 11691776967328985769 12793147463465553145 10830588519303932749 4371854414471349528 5560528298785520028 7898553429916330489 16649313403899190264 15472721743383797542 12347918914852872457 6868100037101963059 14953851707238549681 12088042100132247129 13492604547222747897 13494094044637394350 16708456044823098007 15131336403461492534 9176449757927938757 5833919551155799651 29438104298393517 3591816584659424049 11584705691168392530 5437878143084584970 18371217053989922713 2802512634175117743 11837532444181704475 16118588702962182894 8984296619752162716 7201680895202981853 4091724804688721789 5968369765116778978 4155152784985075337 4210077928997041405 16557251315718674546 10993846863199278607 7503056425247716222 9818437647789560324 2708499022187990355 16777491385060871357 1771463044674780468 7523397803199916399 18394753477238730728 15127371811797115060 2714469621512885044 9973320318629756928 11977967032450038091 13078921217793240303 2629678842960830138 7434975684335425015 8868946247136476025 15703304341651261986 14978717239151977507 7079557288093974517 9517110044547929577 3098903185545963887 16719572091663780664 5586623903934718375 13928355338724413752 5533347847424878635 7237496321485874165 4700843170714987775 756045081894803732 5851231322241608950 12246048520586113394 16689779018653266971 7516052038030205820 1407506637185005675 2056970561576580309 6410791214395081663 12386864114858405729 12359167971152550257 18317625140151405054 3191767772050762496 10465466182414474829 15635181811647724041 5879896416483450707 14861469955019833264 16247937440857589730 1572761469764848439 16274596986382911739 13883188445034429997 7228343943677438854 14578603406348876215 4865396754424356758 15386845182616058872 7650288480758832893 5856754956162810754 9625529190188008178 17196774160295051891 17439086844500026627 13773677230794976803 18341106195056620720 6347504647186527810 9512465361894646700 8949971927701622475 1333758838026201791 1614424768060750499 10445050911330967454 11439177957495743975 12877207583811836836 13957862837760419228 12050264001057775151 7368045709357110637 9478600439623645450 14709503387932234362 17270664054132028336 10598483439245786225 4250091403446637246 3181922371302100076 322208108532926806 15047159019346467486 1536418567955118408 5198206319442630364 7773211521348436728 8202954095744989819 14305810701720509014 1525579627146703332 16510968563567693911 9244592120944364011 12979230598845518173 8448748941998821740 16383939950550465407 1781479074331330451 11413163242588041925 5866501020757782676 14881883417498279342 14870773967489063407 2327959483080803897 11232168138539342982 5222262592279537757 14878227137478869913 16929603996453119442 9155692287931374605 15327408979759444333 9716590156407094591 4647853245661280002 17575623822244830711 805149625769734859 13875973189626958838 15304789680815905677 12452526479756785328 2467545591695500225 3771678254223325785 665458737187248364 12709074468899227163 12119592531389903011 18154930088440456690 17291847256205479548 12804398759690531260 13251461195811075864 12309522818507245739 10585984276361158065 5890439758259218471 14207281179430702557 16740590133243759324 1674904120899952511 16183110553539640377 9463274002076569354 15696520022379067179 14102430973141609428 18245784141735643161 11787607548328523532 16298999067131003037 15165770212785448359 2658721215757859443 8670112919957918988 11287551425609822594 8928524627672430665 12212685925297299556 5342160007735369623 6884784084885342305 5868679266218822590 315760425153940435 16060906958761400616 5789561016218805020 3753222251067186130 10607693180287469158 14086166155785436366 5914299172270434808 8251145633138304195 16159455157134558133 17345125405504352551 18391547566259834467 4598372526241874620 13169422654778915531 11203544701156013037 18413264474069432463 3944673026151360525 2205206478543549346 242536955791700531 1579068538064797165 8305583385944563832 8311524606487358768 12050058969841138288 4813464681739230262 18131979360465237519 4213571349595315437 2995995341247161200 12892226813987449268 6433688035954988560 454029867125314727 7662582064653665056 9455348401365465464 7482285129497409360 9493516592676233029 342003301167268017 17361398380186913703 9691198595339372830 17923273376443832610 5293527006906088980 15469344259168783640 3544116135748508185 2216917122550792815 1551793149619433960 5591608319836276612 6307954926081818105 6645023607482099604 13879952137465101603 18160204586814811001 6663172219407606703 1596391485537288997 2415207282037050529 8663697061247366736 16182830651414283553 1363216800170102323 9737562510561816741 11303065126165937365 6339761777656132286 5638736647344432336 7593198760141656130 14515419152153172391 13164866206542465980 11513794434098537850 11539558046138825448 5054890490435271999 18412582174426314866 15613440019076087056 2601042713862699017 9906044646951764249 15799237454383607043 14746401574114645429 15787729844666358471 6979015206378728308 13090914236214022752 15535639657945380803 8977377759962300447 909776241163322502 3640147849167108049 9906629104447851715 11284971306622992423 16084845130663230108 3893084715378461607 16483065793656788990 1028809853314620624 17791175904635921669 12266547263652233477 11395310611176482940 17209542898593588731 2097402731646215401 12161557693956684817 12304689922303610006 5289126816276062940 14130554545285563981 12531538267883810654 6151915868985180380 13362111854299172464 1969659839594522115 586854575150952161 5944657010044882670 10960472478173614235 12368624864223051845 5444504314026322708 17785531536235655131 13137096596981295263 5058875449921473444 17252303421257743130 10823583552789322857 2110769966736220874 3056770257457288214 17592912626811817733 4165227092120797295 10691323280281187625 7152299056962711130 13473451778285782971 3946406100267705698 2924456387112808613 6392211671381213220 3701055046942940894 171
next_genome_id: 10100
next_species_id: 227
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 8, 25], [12, 6, 27]]
  splits: [[1, 6, 9], [1, 7, 10], [2, 6, 12], [3, 8, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0758117175868305, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5273008169164826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0887768353719578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7613133895923297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056124350103702814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6723463253182835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2750975767302222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7044059975559303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.332515785777205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4244849936815474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48097749570948617, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.264899489839673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2953803316194556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8014590774853885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39487271700100224, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03303007626025534, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8588019663702828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.733047940791757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9769023596372755, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9043454670863239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0758117175868305, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6720734559442803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6446526077432229, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3232424466530435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7730204825127808, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1323986445126266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3774714816781928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8625407190120273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.3418692236085787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0596585495218627, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.583954305653033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5440964551317968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3507225294182761, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21951833437902102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2449355262093374, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.9698781207904594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5627262541069276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8174001880915202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6526353195904546, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07134458142843705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3135569981175443, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933059619411637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.111383408859204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1323986445126266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3774714816781928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5293492310148553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8625407190120273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5748428759425637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6065705967479262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.246452706618281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.979911152002488, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.897084800197622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5507438222593812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05646838168668439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6723463253182835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5437993519423974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1494733140860673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9981238201958176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0763020065052396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4663964783865906, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5364390327913204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1852036077489716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8821162155436435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9296667243752531, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1355277345843955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6250603453665737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501781653600859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05279005732605446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6980283906585869, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.532779578250465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.26669364384226557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.149889069302408, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6717070958030962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.068062432481445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.012413539168623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3305766295691783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4100976506171319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.06117697272749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4437427861130987, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6717070958030962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.068062432481445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3636168679459497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8846192118468246, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2572708322466992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.61751631025726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.006264473582591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3459609806102393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09576501751720312, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.293176633216836, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.773395416155692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4821037404356545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7137979525252691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.133608329597138, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0792517329777214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8309352694728713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8821162155436435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.829226452261688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20205988694941363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2898465092457667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4059577963442186, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7807424075790821, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7893087794053435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5319414500566748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6678736378853034, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18893866676201077, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7216518622876618, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1386656056698357, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4113008421815472, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8358964258555903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0935157337075412, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1202745223678274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5808338016420782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.894537802350753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2740027308711963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5426887599483479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7421743593488117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8622003445889971, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.413206030990195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1852036077489716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17525497475255908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7927013716866189, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501781653600859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2390035310811967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9778812533581163, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0758117175868305, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6720734559442803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4598654555120631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.894537802350753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2555344818260498, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.366101312789153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5654250572164994, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7421743593488117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7553963835418598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6720734559442803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07134458142843705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3035783697519736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20816344710010093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933059619411637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8254286176964738, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1323986445126266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5595149039492506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4744987841499144, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3774714816781928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5293492310148553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.08820719890986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8869331926212587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0887768353719578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056124350103702814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3555144685156091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7152241661279972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9242561740929107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1882505529448224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8894295498598808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.229271748328469, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.268975806423648, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7457579204206253, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5364390327913204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.031779601335955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0856026859699264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7338922947274433, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17525497475255908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.23636254857291, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5808338016420782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3812353367989303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.887675430261805, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5242011485152054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7421743593488117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.068062432481445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5364390327913204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.30228332084483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42095873044606064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17525497475255908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26243883932724305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3156654571314026, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7537393583461311, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.092990134988251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.268919277274292, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5849272122420832, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.628859093239501, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2890300110766093, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.463293238290745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.31058087024634684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.677461840707523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.264899489839673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2858623600631955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7311539317765978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.0503917716962423, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.523006226308371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0010804282680654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1892753273787253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48500465901275114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3006199942726967, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8362995861960074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9691775502969726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.897084800197622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1544591936585866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7613133895923297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6723463253182835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.896740630001027, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5833593269948636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.727824900075623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4454105120431446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.332515785777205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06408760266063607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4663964783865906, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.264899489839673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.517620768982075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39380889941081915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06915301805018612, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.549275385789973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5193225756281302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.006264473582591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4437358611490184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2740027308711963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.562791666485102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3253608320770077, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0865191447058264, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6720734559442803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5634588106864926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.841747630159847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5595149039492506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7871169249871843, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5770447454260971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1116222412334047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8796317916024023, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.08820719890986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.031779601335955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04210317308491773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5808338016420782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.894537802350753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7869113745312077, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4220144848811396, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3163524937471134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7421743593488117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4821037404356545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08955726786098561, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.006264473582591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16252709169457064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7320484913574814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7258803187781697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4821037404356545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8616333084886907, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6033461058310211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9230575307013903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34478722295968495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9455889441160941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1323986445126266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9319353641085416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3774714816781928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8769980399078894, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8734587689422465, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8625407190120273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -3.081891083426369, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6036023563849164, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0880831056821267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3054180953736056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0887768353719578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.806552864834444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1092106638934951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.691295613369096, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2750975767302222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5227013483465106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8894295498598808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9263233959241326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4244849936815474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13293091740430996, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.974811061277296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.712314662228854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9150522610071845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0463525994539935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4254493597099929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.689051142151356, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.357758911561062, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5364390327913204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1852036077489716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7030424806231568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05023380192886445, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26243883932724305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13257758840183437, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501781653600859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0558182327679937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5579915689850425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5164826281456953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8474381080451256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6717070958030962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.068062432481445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0559283898916343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6688022828501166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.024604990635081883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0865000154692589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7382159616429792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.421802608671592, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0070885756163527325, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.563400168820131, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5865369331288992, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4141148149330619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.677461840707523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.754977066868995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06275505010038318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2477864891219705, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5129678039408385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.61751631025726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5038718757495311, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8187726308934249, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3841275131816967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8579133286224314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3160618182684321, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2740027308711963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.814336209883992, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.773395416155692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.288283544533152, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0909622358603428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7043555054725468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4863790452613898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18280768984474288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1498150677498513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1573831738288768, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.006264473582591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7275914819673222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.869757632263628, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2740027308711963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7320484913574814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.773395416155692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.518645698888793, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.031779601335955, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0856026859699264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1715773201045214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5808338016420782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.894537802350753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.234995827697364, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5242011485152054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.08820719890986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5364390327913204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5091216600490909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9072293036611795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17525497475255908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056124350103702814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43581970552912347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5333325582268613, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9263233959241326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4244849936815474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4933597542678438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.937614911527314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3931751037698747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0758117175868305, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.64369828422416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0856026859699264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1715773201045214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7613133895923297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6558406364401795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5437993519423974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.616805104284516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1494733140860673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4454105120431446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5242011485152054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9382302564494198, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0559283898916343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0139217493923156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06275505010038318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31759402988458246, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.494930546472593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.5320211832338844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.603766655001792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.799297697136829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7865867918572749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.8965052724020737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16101770003504623, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.085341259734895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4598654555120631, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19223902189428385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21113240640240605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5595149039492506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.466271381860003, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.201851397618381, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3325464849561481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2473374307219448, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.3381526787577767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8309352694728713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.325797642942795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05279005732605446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5990639696393376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45532322089351385, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.922814086808319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5364390327913204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2966520162313508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1852036077489716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17525497475255908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37448679277384833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8297074207227979, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22747968612748637, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8474381080451256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7909493673902757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.068062432481445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.61751631025726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6997859003943527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.006264473582591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2740027308711963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1734272055743915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7320484913574814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.773395416155692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.209867040571517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5595353440949906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4224195245445377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.430163763979435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3821691379290477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6558406364401795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.006264473582591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.327212537627294, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.888932881025135, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5242011485152054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5800447074068273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2098426984441815, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5595353440949906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5191517747618732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9827059797357991, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42669843096542054, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26181507022492295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.417448810272496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.799651966729829, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5242011485152054, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5293492310148553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8625407190120273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.583207221618039, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14198075247539999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4543162322712564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7871169249871843, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48500465901275114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.261243402726119, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9822283030263352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1466970825996987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7917306134589186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7613133895923297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.316846489886121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1081374263801003, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1494733140860673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1892753273787253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8039125009124914, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2132440744779953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.396376005342386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1852036077489716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17525497475255908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26243883932724305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501781653600859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8707108818990172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4382876069720174, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6363201474867823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8474381080451256, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2295500821776297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.068062432481445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9579370271402343, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4802440020283756, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7613133895923297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.61751631025726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1836991227112936, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2740027308711963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.939031841347043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4738457819055262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.332515785777205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8914863417490115, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5595353440949906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7163332141749588, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100399541188707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7556602636835672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5629521960295875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1069986863414154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7701328404400423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6694028601603814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.11832343925126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4485658055678776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.924480422295064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.344876781082055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39184799979186824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1368257876495986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.035426545249876, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6553226608257572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.897084800197622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7637003397045241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8595977907636931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6139467950150221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5437993519423974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.633068068165782, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1494733140860673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4454105120431446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.332515785777205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.853721605334912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8814319033658281, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4663964783865906, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5364390327913204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.897084800197622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1544591936585866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7613133895923297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1839131575144113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5579915689850425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1494733140860673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4454105120431446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.332515785777205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6717070958030962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.834297105032032, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49753772357199805, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1518794480122074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9230575307013903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933059619411637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3461617552211875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0467139136361763, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.271709259188359, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5293492310148553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8823229938265937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6065705967479262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.052132633999929734, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0559283898916343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.371411827132741, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06275505010038318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3168349165217535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1742886045135368, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4141148149330619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8133936155971425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0559283898916343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.27655415516625204, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6700677118084404, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6031797689948613, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3148216649583047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9063032662489059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4258573038328617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0830301930232524, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.010174644675453814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9272019478758142, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07357002383938172, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4141148149330619, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.677461840707523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07134458142843705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48724602690569196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933059619411637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3774714816781928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5293492310148553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6348508784398375, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9656813094724885, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7682645924186222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100399541188707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.16480448545265802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1306498231114335, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49486790256649105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6169427261294242, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1978351538785177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05279005732605446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7679574439164404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.6347743952603944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5990639696393376, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.476780587413971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39184799979186824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.922814086808319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6720734559442803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8309352694728713, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49486790256649105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9883759558396903, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.008594816772890299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.568509523239415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5595149039492506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49511150424230854, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.6626885016607442, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.924480422295064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.088167716323219, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.08820719890986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9678781932163893, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0559283898916343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6688022828501166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06275505010038318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29241470575208967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7643161509931918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2155135667771257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2143930295003624, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3593519502581721, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7871169249871843, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.043751395587885, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9122024235163979, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.08820719890986, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09439486721870817, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3434471139653732, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933059619411637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6740795730259527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10918981895581958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516629971264433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4041474468413178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.5156387178255066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.679076158793559, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5293492310148553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8625407190120273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07116867849512706, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.4025188345739523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8978422937151136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1392765810975003, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12489915451580427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7345931033122458, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1422729179124801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2740027308711963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.326321539257667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7320484913574814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.773395416155692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4821037404356545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5017663282289078, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.485104612886697, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.33209522813591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07134458142843705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9230575307013903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.111383408859204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5595149039492506, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.2112111467922597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5802530950324327, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9710282604725249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7734093925813164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.264899489839673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.304129385078946, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32024406270246925, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7582997293167557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3148216649583047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2898465092457667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7893087794053435, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3028228630331017, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9366181221991834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6939776508818758, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.610321168931704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39184799979186824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.922814086808319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0559283898916343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0880831056821267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5273008169164826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6336269362609733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0865000154692589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056124350103702814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3555144685156091, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7382159616429792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2750975767302222, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1009308523769037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20019675807251275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9345509130036536, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7298269585296716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.677461840707523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14021908605099573, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5364390327913204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6688022828501166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4714463421301371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7310494960546208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45810211202537965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39839337649141415, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7382159616429792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6331955433259835, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6256725067004831, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.563400168820131, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8102714992986004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6717070958030962, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8522269674330545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7682645924186222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.213254748172083, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30037085876306246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16448698816968677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26243883932724305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11929162029521173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.501781653600859, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05279005732605446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5047849452440403, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.5579915689850425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.514149009179846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8556336021205184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8132349626756821, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.068062432481445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.094672147195424, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.264899489839673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.318940417653174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5073010862831211, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9924417790603566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6270738400690496, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2049995992610414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9268000632811315, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2404663014585302, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.639109725977506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1892753273787253, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0056444144327257, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48500465901275114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.316380193292815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2048052325102423, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5323062100164762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.006264473582591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2740027308711963, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0246195176355775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7955815749331858, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.773395416155692, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4821037404356545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3314227290749394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.264899489839673, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6720734559442803, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22514906421240122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25308605833441233, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5206263203184274, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06063600690028384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.523006226308371, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.48500465901275114, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4824125228871847, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6688022828501166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5273008169164826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7337762224465897, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20800451742936765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.056124350103702814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7246339225708254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4928621113467353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.310092711730365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8894295498598808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.563400168820131, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.261776235530461, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.220831467686891, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.038277107531439425, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9851878975841182, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3168930350871086, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07134458142843705, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9841641502802057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28004512687880917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6933059619411637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3582845539810782, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.111383408859204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.29922112451405236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7457350754333194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3774714816781928, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.457203138000799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3702152147367603, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5293492310148553, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8625407190120273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.6065705967479262, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4429512542455618, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.36915383573221794, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.728157714652955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1715773201045214, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2092633463558167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26243883932724305, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.36758000013407155, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6558406364401795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.894537802350753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6477862609397667, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9714736289724295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7421743593488117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.068062432481445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.491626940894956, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8273838889313687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06275505010038318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5323854916459523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0865000154692589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.031359738749275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47116996229608954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24931488621622852, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6240032751030682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.468789863927189, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4977413978372014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32116653721621097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.677461840707523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8362995861960074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0923012167891386, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.897084800197622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.542745981758531, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.006162731666948959, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7510996699267511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7382159616429792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5437993519423974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4024860252832334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8495733988987357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6522872235552841, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8485802804652698, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5104139516026092, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1310745268891096, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0584665299266973, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8362995861960074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4665499003843159, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.897084800197622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1544591936585866, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7613133895923297, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6723463253182835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5437993519423974, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5833593269948636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1494733140860673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.208067008965042, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7531020148593126, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1538836141335982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4663964783865906, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7682645924186222, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.288913549160202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3951117754055429, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8821162155436435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0865000154692589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.046095949386532886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7382159616429792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.03602509029010062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7707569147937248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5200768016235054, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.11832343925126, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.020754075493558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7752057197765012, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2952072542954502, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4892816314957489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.39184799979186824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.677461840707523, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6344099980242447, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8362995861960074, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46532282468754915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9614118254864196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7034191184924096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6723463253182835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.716385448325603, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2005839968944607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1783617367058468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1494733140860673, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4454105120431446, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.332515785777205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4663964783865906, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.003187406971318918, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20295441544611104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1938404810105423, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8004696889403857, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8757843656744364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6704708907217254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.33651756306185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8677940961548535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7516436952858481, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8409771849710928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0398756134498766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.558588715605931, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.161832323952488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7356778877811267, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0231375928119313, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7199204173172078, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.670096535222848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.15121871135572995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.48926532970602027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5782053081697236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7145461290158842, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9753219298608962, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2397466145419314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8596320462607652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4181910279794254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7368658458105439, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7252979640046303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7309181308283021, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.908269447675258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.25265419727820937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.027929447604447932, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5177883427959997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.06692989998529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.509151859244448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35207727508986053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8341703837736173, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2882443089202518, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6313653104444934, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0746254558275341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5284319658954821, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2082046867734455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2064806637004456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6704708907217254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.33651756306185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1074161717636843, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7100450609855795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5578868821816092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2693410894849437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.632471856514184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6181042904534697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3142043796321485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8587427647102557, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8818467079143222, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8675564707130787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5882103241449077, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.421510214775721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8646003152404009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17324866703873118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7741817823452629, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6217314684528918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.0737508197757704, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14002274221014716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6645379277041785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.68972808051177, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7783337188241604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6800654404031848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09560006939048016, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.001278299211851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2294196175153935, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7886147768942804, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5568000742421446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8093610365139062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.838098460292239, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5194291829943255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.371395986550054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7502818754389735, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10387231915213192, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8675564707130787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3905688727799832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2082046867734455, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0134579334300682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7115050098727309, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4181910279794254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8016012121383673, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.33651756306185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.421510214775721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7582334138869389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17324866703873118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6217314684528918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4937175795165603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7530889625179034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10081187376019657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7881017464058218, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0963490685164955, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.376179513232101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5760605912577212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8187417314441174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4484743799572377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.05154466143675443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10618012184534664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9247389657315723, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2087443314364943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.799579004985872, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7294829965577896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.376179513232101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.533563522757727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6800654404031848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0174366750986654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24175212562661313, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.071869464395977, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4360602209058575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.689414168825862, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5936055877314534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4181910279794254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2324670581543518, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27316966118673447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3210089133149853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6331993885992249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1696221487506206, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1789977211642835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0963490685164955, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.420872086803024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2627745687808707, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6172474031131567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7191102616095066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5916189658822545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6808360102484596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8155231185473717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3784711751484346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.040175257460227, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1949627659672177, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3045635338877226, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.054063525176845206, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2055225165375143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.246564241737995, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.22592111630324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41273683898423497, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.40496648203486185, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11351734182503248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7113600279690988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4937175795165603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1099467520130456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34479884574521114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7728490188323045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02668875029533646, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3542890721989782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13478373492454918, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.036714390790114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22088637278472545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2455043494222616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4490862581533626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6350590740718017, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9598945512605117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2087443314364943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1069080826603135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7881017464058218, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9728866024301838, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.376179513232101, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7131778822740427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6800654404031848, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.282684669625135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6084402520251933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6319798602885123, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7165240200348595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2140062546816224, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.93299640222016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3784711751484346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.537252910777571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.22405046143933904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4181049925892717, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5177883427959997, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.06692989998529, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.46399606826145906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.115536487342993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9875735506564657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7573024220786184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8657521947826513, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.039767849438777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2921274269237577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5568000742421446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2693410894849437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7295507051576002, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10247732049401925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.13943492978321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.875654958832199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09417977711478415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8675564707130787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6096075284455664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2317342555936777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7945259960564057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9277939089198535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23793833194384928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10081187376019657, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7170436603328622, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8876421512004038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4795556048607157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1235081967187934, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1604873283099022, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8419870061534243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.757018028836765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9127826440808695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2646149863499734, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.371395986550054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10387231915213192, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8675564707130787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1976398103636305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4549055402616295, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.537252910777571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9759562324277955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0120567419553685, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29530663742382496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8901290389819796, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.115536487342993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6424596653238774, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21113663668294103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.525285183728158, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5568000742421446, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2693410894849437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9759562324277955, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5123176155922589, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9393927955385433, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5868879863687697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.115536487342993, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.371395986550054, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03691600967704334, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8675564707130787, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43389809982583594, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4709838882252204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.421510214775721, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.709171008396352, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.653904395647873, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17324866703873118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7432892718459633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.35847977499889, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1441241202793808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7294829965577896, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6410756953804762, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06382902416306124, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9918053710998356, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7465530603816912, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4874602826212464, enabled: true}
species:
  - id: 10
    best_fitness: 6.990842868317486
    last_improved: 75
    created: 7
    members: [10000, 10001, 10002, 10004, 10006, 10007, 10009, 10013, 10016, 10017, 10018, 10019, 10020, 10021, 10023, 10030, 10033, 10034, 10036, 10037, 10042, 10043, 10046, 10047, 10050, 10053, 10054, 10059, 10060, 10063, 10065, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.264899489839673, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.633611116916826, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7643332798728653, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1651613324255425, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.19554796260843407, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.854690539558473, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2365262973442392, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.6988516642121145, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1543371774097102, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.8943161512824487, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4430504326625343, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.9725259232736567, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.523006226308371, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.2626462049314235, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0550365731754017, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.1892753273787253, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.3403460444241904, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.48500465901275114, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0570976308496713, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.193582952929499, enabled: true}
  - id: 219
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [10005, 10011, 10015, 10022, 10024, 10026, 10027, 10028, 10031, 10035, 10038, 10040, 10041, 10044, 10048, 10049, 10052, 10055, 10058, 10061, 10062, 10064, 10066, 10067, 10069, 10070]
    representative:
      id: 9917
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.678046381879465, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.631335306870996, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.024245315646721277, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9448368301062413, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.405588475803567, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.07184782179079818, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7984341113667814, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5595149039492506, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.518455970808037, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3987867384174297, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.0418838336853877, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7421743593488117, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3568523431635875, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.17393126041924722, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9608133880396457, enabled: true}
  - id: 222
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10003, 10014, 10025, 10029, 10039, 10045]
    representative:
      id: 9920
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.9193003938555395, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.024245315646721277, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.5880183592540233, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.1168721694863546, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.5730766066140002, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2639725137623277, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7267396838008542, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7984341113667814, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.3974762569408579, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7355058693626817, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.7841746178446596, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9574711255631212, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.795629343212871, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.8884185170081764, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
  - id: 223
    best_fitness: 9.91364001997524e-25
    last_improved: 99
    created: 99
    members: [10032, 10068]
    representative:
      id: 9925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.9347338349467407, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.1182374737300464, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8923742415946019, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8742715646286321, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3661356835541938, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0816025139180185, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.13881681420576, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5382585441839498, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.3421137992471177, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.4017688791291696, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.08204077823574663, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4777627012096985, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1792639182550335, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.08634357529795533, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.1426851886906073, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.8644128303350591, enabled: true}
  - id: 224
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10008, 10012, 10051]
    representative:
      id: 10008
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.012413539168623, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3305766295691783, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4345850588394811, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4100976506171319, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6510061525045314, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.06117697272749, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0441156730948988, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.4437427861130987, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7233189846681116, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6504065566354666, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6717070958030962, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.068062432481445, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9655378685913317, enabled: true}
  - id: 225
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10010, 10056, 10071]
    representative:
      id: 10010
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.133608329597138, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.0792517329777214, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8309352694728713, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8821162155436435, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.829226452261688, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.20205988694941363, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5706959215111737, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2898465092457667, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4059577963442186, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.7807424075790821, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.7893087794053435, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.409597426463931, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.5319414500566748, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6678736378853034, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.18893866676201077, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7216518622876618, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1386656056698357, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.9686407010764397, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4113008421815472, enabled: true}
  - id: 226
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10057]
    representative:
      id: 10057
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8978422937151136, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5097795137926129, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4722684928160575, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1392765810975003, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.12489915451580427, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.7345931033122458, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5403698430824537, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.1422729179124801, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.9323477255934429, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.751492960537197, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.2740027308711963, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.326321539257667, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7320484913574814, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.773395416155692, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.4821037404356545, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.2808538847906789, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5017663282289078, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0417421363183947, enabled: true}
champion:
  fitness: 6.990842868317486
  generation: 75
  genome:
    id: 7552
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.089109106549129, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.506278001912113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.586175004591285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4069417926110326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22239784692863016, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4577841308456229, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.040502186775626586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7048643140980796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9026534791165153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6867506803140553, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4633241247024517, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.2327013221442384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7223686567673002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.623144313345982, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0588827373199052, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4677634807429252, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.040366519087693, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.34588104644840434, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.588697219370492, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0758117175868305, enabled: true}
history:
  - [0, 9.427152922864957e-40, 9.427152922864957e-42, 9.379898725933586e-41, 0, 59, 3, 6, 20, 0]
  - [1, 4.898069964531885e-19, 4.898069964531925e-21, 4.8735180807784915e-20, 0, 142, 4, 6, 20, 0]
  - [2, 4.898069964531885e-19, 4.89806996453324e-21, 4.873518080778466e-20, 0, 200, 4, 6, 20, 0]
  - [3, 4.898069964531885e-19, 4.89806996453324e-21, 4.873518080778466e-20, 0, 300, 5, 6, 20, 0]
  - [4, 4.898069964531885e-19, 4.89806996453324e-21, 4.873518080778466e-20, 0, 400, 7, 6, 20, 0]
  - [5, 4.898069964531885e-19, 4.89806996453324e-21, 4.873518080778466e-20, 0, 500, 7, 6, 20, 0]
  - [6, 4.898069964531885e-19, 4.898069964531885e-21, 4.873518080778493e-20, 0, 600, 8, 6, 20, 0]
  - [7, 4.898069964531885e-19, 4.898069964531885e-21, 4.873518080778493e-20, 0, 700, 10, 6, 20, 0]
  - [8, 4.898069964531885e-19, 4.898069964531885e-21, 4.873518080778493e-20, 0, 800, 9, 6, 20, 0]
  - [9, 4.898069964531885e-19, 4.898069964531885e-21, 4.873518080778493e-20, 0, 900, 11, 6, 20, 0]
  - [10, 4.898069964531885e-19, 6.4113508140098764e-21, 5.086261310062949e-20, 0, 1000, 8, 6, 20, 0]
  - [11, 4.898069964531885e-19, 6.411350826857846e-21, 5.086261309900998e-20, 0, 1126, 7, 6, 20.01, 0.01]
  - [12, 4.898069964531885e-19, 4.898069977379855e-21, 4.8735180806493754e-20, 0, 1214, 6, 6, 20, 0]
  - [13, 1.5909869822772937e-13, 1.5909919037104224e-15, 1.583012010511315e-14, 0, 1361, 6, 6, 20, 0]
  - [14, 0.8845884051281714, 0.008845884051283304, 0.08801543501127103, 0, 1441, 7, 6, 20, 0]
  - [15, 0.8845884051281714, 0.008845884098096042, 0.08801543500656633, 0, 1500, 1, 6, 20, 0]
  - [16, 0.8845884051281714, 0.008846313786942967, 0.08801539192505305, 0, 1600, 4, 6, 20.01, 0.01]
  - [17, 0.9363625814684646, 0.01820950986596636, 0.1275191321137977, 0, 1734, 6, 6, 20, 0]
  - [18, 0.9363625814684646, 0.009785328570324757, 0.09321898675702527, 0, 1800, 5, 6, 20, 0]
  - [19, 0.9363625814684646, 0.020061275490743723, 0.1315712919729888, 0, 1900, 9, 6, 20, 0]
  - [20, 0.9363625814684646, 0.009363628383934001, 0.09316690025556729, 0, 2000, 5, 6, 20, 0]
  - [21, 0.9363625814684646, 0.00936362581468773, 0.09316690051378407, 0, 2100, 10, 6, 20, 0]
  - [22, 1.448141428686405, 0.023845066458793394, 0.17079314277852936, 0, 2290, 7, 6, 20, 0]
  - [23, 1.448141428686405, 0.02613639545879829, 0.17185472340508867, 0, 2335, 8, 6, 20, 0]
  - [24, 1.448141428686405, 0.029851381983317674, 0.19911387984236162, 0, 2400, 8, 6, 20, 0]
  - [25, 2.0838488315335884, 0.035319902602492875, 0.2512924590626791, 0, 2573, 7, 6, 20, 0]
  - [26, 2.0838488315335884, 0.0208427541530257, 0.20733991643167154, 0, 2600, 5, 6, 20, 0]
  - [27, 2.0838488315335884, 0.0211608317171871, 0.2073327500348215, 0, 2700, 6, 6, 20, 0]
  - [28, 2.0838488315335884, 0.02119393662412466, 0.20733477716369098, 0, 2800, 8, 6, 20, 0]
  - [29, 2.0838488315335884, 0.020838502814311318, 0.20734033936336788, 0, 2900, 3, 6, 20, 0]
  - [30, 2.0838488315335884, 0.020845832290653857, 0.20733961552175814, 0, 3000, 10, 6, 20, 0]
  - [31, 2.0838488315335884, 0.02096015926120232, 0.20733001506319448, 0, 3100, 10, 6, 20, 0]
  - [32, 2.0838488315335884, 0.02321161930635414, 0.2083247172503692, 0, 3200, 9, 6, 20, 0]
  - [33, 2.0838488315335884, 0.022529915121636025, 0.2078527239011729, 0, 3300, 8, 6, 20, 0]
  - [34, 2.0838488315335884, 0.020838509721133137, 0.20734033866926743, 0, 3400, 1, 6, 20, 0]
  - [35, 2.0838488315335884, 0.03015238630461371, 0.22625198938888008, 0, 3500, 5, 6, 20, 0]
  - [36, 2.0838488315335884, 0.0379132366193903, 0.23804323533375116, 0, 3600, 8, 6, 20, 0]
  - [37, 2.0838488315335884, 0.020838488681346686, 0.20734034078373856, 0, 3700, 3, 6, 20, 0]
  - [38, 2.0838488315335884, 0.020838488315352784, 0.20734034082052216, 0, 3800, 5, 6, 20, 0]
  - [39, 2.0838488315335884, 0.021080075525013803, 0.20732940385280194, 0, 3900, 9, 6, 20, 0]
  - [40, 2.0838488315335884, 0.044236920697220475, 0.2517668138587462, 0, 4000, 12, 6, 20, 0]
  - [41, 2.0838488315335884, 0.0351666625184831, 0.23891318781936086, 0, 4100, 7, 6, 20, 0]
  - [42, 2.0838488315335884, 0.034259454523593365, 0.245484690332357, 0, 4200, 10, 6, 20, 0]
  - [43, 2.0838488315335884, 0.03451687123955709, 0.24545371521560866, 0, 4300, 6, 6, 20, 0]
  - [44, 2.0838488315335884, 0.036816203423071237, 0.23727859607316493, 0, 4400, 6, 6, 20, 0]
  - [45, 2.0838488315335884, 0.0365291318403013, 0.23660280684405127, 0, 4500, 7, 6, 20, 0]
  - [46, 2.1628745660640947, 0.04489474199692184, 0.2979455769139816, 0, 4681, 8, 6, 20, 0]
  - [47, 2.190549175969047, 0.0592826667074246, 0.32843722215272697, 0, 4788, 6, 6, 20, 0]
  - [48, 2.190549175969047, 0.037029791300974384, 0.2508180011017546, 0, 4800, 7, 6, 20, 0]
  - [49, 2.190549175969047, 0.022021618578167628, 0.21794665023562798, 0, 4900, 5, 6, 20, 0]
  - [50, 2.190549175969047, 0.03260429739786812, 0.24159262539666365, 0, 5000, 6, 6, 20, 0]
  - [51, 6.2876217934999055, 0.08509966881918278, 0.6603731381038238, 0, 5181, 3, 6, 20, 0]
  - [52, 6.2876217934999055, 0.06287621793500016, 0.6256104693810218, 0, 5200, 8, 6, 20, 0]
  - [53, 6.2876217934999055, 0.06288135610472664, 0.6256099550642212, 0, 5300, 5, 6, 20, 0]
  - [54, 6.2876217934999055, 0.07852286144837492, 0.6335322888930031, 0, 5400, 1, 6, 20, 0]
  - [55, 6.2876217934999055, 0.06884034614126958, 0.627594138700214, 0, 5500, 2, 6, 20, 0]
  - [56, 6.2876217934999055, 0.06297943672383266, 0.6256009335044268, 0, 5600, 1, 6, 20, 0]
  - [57, 6.2876217934999055, 0.06333553478638827, 0.6255809979946706, 0, 5700, 2, 6, 20, 0]
  - [58, 6.2876217934999055, 0.06287621793499948, 0.6256104693810219, 0, 5800, 8, 6, 20, 0]
  - [59, 6.2876217934999055, 0.0628762392445795, 0.6256104672393602, 0, 5900, 3, 6, 20, 0]
  - [60, 6.2876217934999055, 0.06287621798695224, 0.6256104693757978, 0, 6000, 4, 6, 20, 0]
  - [61, 6.2876217934999055, 0.07698518084401021, 0.6318110209344535, 0, 6100, 5, 6, 20, 0]
  - [62, 6.2876217934999055, 0.06288010896638468, 0.6256100795154583, 0, 6200, 4, 6, 20, 0]
  - [63, 6.2876217934999055, 0.06287839514865878, 0.6256102509378044, 0, 6300, 10, 6, 20, 0]
  - [64, 6.2876217934999055, 0.07391680358026957, 0.6340880327285843, 0, 6400, 3, 6, 20, 0]
  - [65, 6.2876217934999055, 0.06287621881026223, 0.625610469293052, 0, 6500, 5, 6, 20, 0]
  - [66, 6.2876217934999055, 0.06288251664253441, 0.6256098394293438, 0, 6600, 12, 6, 20, 0]
  - [67, 6.2876217934999055, 0.06287792532566934, 0.625610298012435, 0, 6700, 5, 6, 20, 0]
  - [68, 6.2876217934999055, 0.0632400058712133, 0.6255812497768276, 0, 6800, 6, 6, 20, 0]
  - [69, 6.2876217934999055, 0.06317437223063802, 0.6255875370029892, 0, 6900, 4, 6, 20, 0]
  - [70, 6.2876217934999055, 0.06294184223921905, 0.6256042146047283, 0, 7000, 7, 6, 20, 0]
  - [71, 6.2876217934999055, 0.0628762486399128, 0.6256104662951355, 0, 7100, 6, 6, 20, 0]
  - [72, 6.2876217934999055, 0.06287621793499905, 0.6256104693810219, 0, 7200, 5, 6, 20, 0]
  - [73, 6.2876217934999055, 0.06288247008563161, 0.6256098441087823, 0, 7300, 1, 6, 20, 0]
  - [74, 6.2876217934999055, 0.06287624587583872, 0.6256104665729215, 0, 7400, 3, 6, 20, 0]
  - [75, 6.990842868317486, 0.13278464663541237, 0.9308216563305308, 0, 7552, 7, 6, 20, 0]
  - [76, 6.990842868317486, 0.10114572944204153, 0.7281798676078665, 0, 7600, 2, 6, 20, 0]
  - [77, 6.990842868317486, 0.08060699108470866, 0.7026139288377519, 0, 7700, 6, 6, 20, 0]
  - [78, 6.990842868317486, 0.07022065177726759, 0.695555640107302, 0, 7800, 6, 6, 20, 0]
  - [79, 6.990842868317486, 0.06990860344311989, 0.6955800653143691, 0, 7900, 9, 6, 20, 0]
  - [80, 6.990842868317486, 0.06991120852124753, 0.695579803934579, 0, 8000, 10, 6, 20, 0]
  - [81, 6.990842868317486, 0.06990954336042654, 0.6955799708811012, 0, 8100, 5, 6, 20, 0]
  - [82, 6.990842868317486, 0.06991882343065182, 0.6955790424908397, 0, 8200, 8, 6, 20, 0]
  - [83, 6.990842868317486, 0.08098892162582577, 0.7030997388649746, 0, 8300, 5, 6, 20.01, 0.01]
  - [84, 6.990842868317486, 0.10214601129788345, 0.7611966869085028, 0, 8400, 5, 6, 20, 0]
  - [85, 6.990842868317486, 0.16830412575122908, 0.984579918507688, 0, 8500, 4, 6, 20.01, 0.01]
  - [86, 6.990842868317486, 0.09590020032774804, 0.7120820034294038, 0, 8600, 6, 6, 20.01, 0.01]
  - [87, 6.990842868317486, 0.07522593563561236, 0.6970275229814874, 0, 8700, 7, 6, 20, 0]
  - [88, 6.990842868317486, 0.0761416430179121, 0.6974153734227281, 0, 8800, 2, 6, 20, 0]
  - [89, 6.990842868317486, 0.07241662398404074, 0.695688030669946, 0, 8900, 7, 6, 20, 0]
  - [90, 6.990842868317486, 0.08110972591541216, 0.7025736470602577, 0, 9000, 9, 6, 20, 0]
  - [91, 6.990842868317486, 0.1057408969593758, 0.7168768377158049, 0, 9100, 10, 6, 20, 0]
  - [92, 6.990842868317486, 0.09186825916550405, 0.7102128768448097, 0, 9200, 7, 6, 20, 0]
  - [93, 6.990842868317486, 0.08438057191956382, 0.7035898220440239, 0, 9300, 6, 6, 20, 0]
  - [94, 6.990842868317486, 0.09251011013275061, 0.7074101902534033, 0, 9400, 5, 6, 20, 0]
  - [95, 6.990842868317486, 0.08116821882473504, 0.7034265047770364, 0, 9500, 6, 6, 20, 0]
  - [96, 6.990842868317486, 0.08350225933934906, 0.7035272538907281, 0, 9600, 4, 6, 20, 0]
  - [97, 6.990842868317486, 0.0930149916856207, 0.7109409672529077, 0, 9700, 2, 6, 20, 0]
  - [98, 6.990842868317486, 0.08117620853017772, 0.7034255871061038, 0, 9800, 5, 6, 20, 0]
  - [99, 6.990842868317486, 0.09284798195728182, 0.7109656185022522, 0, 9900, 5, 6, 20, 0]
# checksum fnv1a64 cb78c056699760a0
