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

rng: 14988738495242921523 14744390188997537980 2942296043845940762 13196694230164754364 13428108611857161446 6788626164922449874 18017449138946675366 1158528089776943659 11608385075261508981 1070136977898930299 7988825715521122115 14132250958544469830 13497144879278647814 7626207204627041876 13573823177727281596 8869915526129654127 6266453421301287442 1659104254540853306 5495331098513396461 4078585742013183639 1881887703776307224 11326759468465437550 2552686426389832609 17584243334967365645 8521140163657580190 14805015989068676329 18265958218462841299 7077677311534413375 1298443361675323081 3241971443796397330 3039760659083736649 9058243003339093152 13791923944888092013 12789616111282684818 5388709686380409699 686799416178059200 14632359942505321817 17247161339588099988 1584888569134824551 6579070841606012867 13997040428494766483 3518964478335988828 5024645802116814519 13331902367525290429 2699774280270910099 3739753958054577461 5889505830099013065 3266218680711481095 17847020127071098797 5866718734789653943 939541847828354077 2823298853269853691 11695911430106673004 13751759241391660707 11565540613762548996 14356777965115357409 12554855045924860354 1928316524575560940 5595468002222025859 197409441771433020 4712494276822185916 11829908457993106180 2446365673514617869 728365623529432913 10922321409014192115 8287972602204241248 8105868046243899556 10477913926703951570 3227987419699668012 6782943315059915566 12631573213808536862 13790204271113777333 9615143457741536769 5395081800696051039 16850215839412189316 17174175804007355045 1061387034054428021 15514602978014770875 6510126050572095122 1967371843425563663 10705762643232788023 17543785861804731257 7660906042048584685 11249776083274648328 1375052565332312068 8728170428451143426 12943823058734614873 8191463423357022679 7038502674319607892 9246854102586358284 16164497804254943475 17943301550901967198 2332608074846013302 7396797281398349026 14401119097376272464 4777038452355181675 14724505418593447411 16201630107427757321 15306207453371654707 8035671085012466467 8586005683491463816 7747182381978955219 3684447542243374186 13449285726575834178 17227625733604729265 1787935379634670938 16309332403473178014 13074971831919468069 18119580004563651325 12802949541529760238 15202328041725140033 9911697527194386989 3556318953223017565 16403099759097313765 3541264491385292913 73275172126465334 14456358200558239968 6897778111654985736 2486248337766576442 659907079416352453 1679963490466021060 17162014681491335999 1661776888886279925 9334497593421950001 3732277409315732672 13678623409041345463 11695525673883145182 14211856303690575462 2636426869233358037 12558824095089773362 11819055381384718011 16764046974746859774 10169675630235550653 12851589212068362064 4770808348688227300 1821117628689606079 14471189318961379173 343727419998950448 4950521751390433955 8417817046975992156 1115162294397423301 280742558000630687 12263349791521375645 16920989717348239036 15458123625861049864 8971672170129938989 13601693925151522690 3786599685471113630 12540504194441431259 1805151572362596088 299147916158142997 2768482850205317052 13528710243900097783 12336770708804674626 3868781293389620722 4218685819174053366 1757049809650699841 14088844300067823354 5853121663009758221 18312155078096043016 10125150278400990936 17549278375490375274 15355975593055135900 15976362020651532492 8836270273133836633 3540242752842171835 15999800963757775427 15502059558999757124 4675464276374196858 5010382982334441508 4964667041349509301 9873716668443133398 4000195063687933044 16205360776909815826 14771249067823813809 2250957686212130965 3256521618015480568 17152801926500213170 8177535735501870346 1679483629797801813 13237273064232747118 9068946972498877356 9737043420001024905 5780801828267005256 13245059993589900688 15608218925505689709 10167828937225504157 17819578247229729432 6968328446060403063 1923647874060474968 10249169113659886920 9343188222054573211 3237434851959284165 4381250575075806527 13069146143828434952 14592231008756977236 2678736195681786963 1194343612496372083 15456579615839133972 15668593145822257328 11874626033062841546 4551230152561110507 2696651610188081982 3234018818271320928 10933983408771139519 1078510933673849435 14054655001326043258 16805525323457064688 5951595749942430855 15486846921229578869 9608310278760733302 12164501840813830164 12536118346584624201 8604205348135065787 10818192539397717772 15908035586995510575 3437733761894837451 6027360730135899242 3127713305404107103 17215042412238748929 3853848074799061230 9233488281271755142 9055026306732844358 11684639507387950350 6215019568420117867 2601148082552868448 18247423944897805776 8034492435344694216 7238554719228534090 17807757207651016483 16009402053181913555 16686188836333825037 3504460506141976713 2166336125832889370 5641585313767538394 5624606129884219304 16590212499664093645 11901496563231849599 1208725352866073190 9158879204093370700 13424466434779685747 5807002627322315490 12677092222256417758 2064922415473997042 3536178246607364709 4551480781844940140 15939454813009769524 11433717528613754182 10908991665217939309 866162588005702577 6439424105977439504 1613293204752434815 1016641748371793999 9259317708392618161 473527482473292725 11349060560514897662 10339689548479165787 6236270770547003003 10442202469545410851 7351369504721576170 5002751517383775120 14081550545670391099 1854728744758152362 5995986692121094447 892712478782630506 16431685106160989300 6579709709232805355 17899176488752164794 15975225861582891769 8259465194757730573 4106803185416811356 15136471342378525843 7310168370792305888 1415452802642263970 7072346961391307838 5172802752985883420 10169626263014252144 1385352157529866977 7288782243562802776 14957463901274761853 9135695539210185355 6663445801992802152 6322013519878950500 18039671488472665861 3524089928389873773 7767276373935685181 17657472941540890951 12059025461542599733 1340415468247771479 1836541729360765007 7267650732897045458 1391516881738816966 8518138709518280227 15436844561842293619 17101681257786817340 6515052635055785873 6694122651918030989 7474818022009333579 4634831642884466142 4604076736825033427 17093959200426175437 14698611285309187042 8851918476656559039 16111448206462808455 7041626464620748852 12658498696593367173 5211291066738243413 14702843578836675910 2417622336546500670 14697778943881254188 1665585608344857350 14861338824141197062 171
next_genome_id: 10100
next_species_id: 156
threshold: 6
innovations:
  next_node: 15
  next_innovation: 32
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 13, 28], [1, 14, 30], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 5, 21], [10, 8, 23], [11, 7, 25], [12, 6, 27], [13, 5, 29], [14, 6, 31]]
  splits: [[0, 6, 12], [1, 5, 13], [1, 6, 14], [2, 5, 9], [2, 7, 11], [4, 8, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3349438089814072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25087110077055325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2372376932635285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.423125332184209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1215705986964015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.304482132380377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8254734130813209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09541511605808672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12716333365507393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.872549482857394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.516608229798712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0282532046621427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0589290586678384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2305003220420685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.423125332184209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1460000025412292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5085942324572479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.218772602225022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.304482132380377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8254734130813209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2568351451022095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9185109972853736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9293526932720453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8067766854350018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3349438089814072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.024976872125007876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7675195844462546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.423125332184209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6126329577191951, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1215705986964015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.304482132380377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1847982279027076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09541511605808672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1057535922289918, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3269500363718123, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12716333365507393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6064240705974906, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.2720521998121255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3349438089814072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.30734026176289, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0005737073490681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345304789252473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5085942324572479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.200172464791906, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.9581150834677805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8254734130813209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20903746152580233, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07296186110278902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06650618921699714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.872549482857394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9935827073981938, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3349438089814072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25087110077055325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2372376932635285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.423125332184209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5937873312225994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.663204274762631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8254734130813209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09541511605808672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.680186069348751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12716333365507393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7480627006625826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8557114498296277, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0282532046621427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0589290586678384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0005737073490681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345304789252473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1855902614605588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5085942324572479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.634988913357293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49680761568829557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6439738971106708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6962562929309275, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3799377113767457, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22046886294990403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.034117799412852645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7094466909312578, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8067766854350018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.025315679352167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0282532046621427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7180206963569686, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2176146494423388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345304789252473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9720954319569175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.634988913357293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49680761568829557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6439738971106708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9633838408482835, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3695994666662368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5818600510346478, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.35027103749055166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.184678662744162, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8126037024683839, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0282532046621427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25087110077055325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2749555006113533, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345304789252473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3119434338188962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5085942324572479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5484457071065423, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.304482132380377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.29539266884971804, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43791071618945665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5659308914519865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8640033677373883, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07234407028670575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.262495513591294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2411760120407918, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.789111977741026, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.40931238606348, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0282532046621427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.64792500806963, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.173530026462892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8581861891791078, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9606782357838325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0986122235678294, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6874463336432739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.94109215529634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49680761568829557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6439738971106708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09313852223126595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0519910880491583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15887479106546598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2657751973019389, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13214088901674836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8067766854350018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.516608229798712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0282532046621427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7647760223684037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0005737073490681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6515279567125656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3119434338188962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0178972143258969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1240663683040797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.634988913357293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49680761568829557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6439738971106708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43791071618945665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15887479106546598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1373021054840225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8067766854350018, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3349438089814072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25087110077055325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2372376932635285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.423125332184209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44481436891656395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1215705986964015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.304482132380377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8254734130813209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.7870247949106477, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09541511605808672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.13810487320581316, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12716333365507393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16412204563362043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.872549482857394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.516608229798712, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9135506235873821, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0589290586678384, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0005737073490681, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4345304789252473, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3119434338188962, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5085942324572479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6781979877189306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.634988913357293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49680761568829557, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6439738971106708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43791071618945665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.15887479106546598, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4797619432598175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3721060888741779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1116827417134303, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28563323496581955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.340962346530066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.060417232872281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120350046899266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7097231433498101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5903573094233506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19402873107816654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17635594306544267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0080003315000379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10261001251687607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8577275987029799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28512855900408873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.010481055308347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5756021461077339, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2651361719278365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2883924926276376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44819306081540633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5244037455566374, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6271624084674087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2846854926559728, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28563323496581955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.340962346530066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.060417232872281, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120350046899266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22570893505457484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5903573094233506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1752244299150331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17635594306544267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42133052374158053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10261001251687607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07224089810421686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.28512855900408873, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8921772567211297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5756021461077339, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2651361719278365, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6682804956116681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.180021620231424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5399392493436725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6271624084674087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2567479688879144, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28563323496581955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.886571685382588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.91653894749594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120350046899266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7097231433498101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6184120418290511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19402873107816654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3054845612514014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0080003315000379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10261001251687607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6173933439583523, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1428803928921807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08514085307372166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6193862919062835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0527275563065566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2883924926276376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44819306081540633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.763612032836386, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6271624084674087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6573296982757693, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28563323496581955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9667931094486002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.91653894749594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.546909160030085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4012722418148154, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.65123096952084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19402873107816654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2165106159529813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0080003315000379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04577097226128984, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8598366023353166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1428803928921807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08514085307372166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5756021461077339, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0527275563065566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2883924926276376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44819306081540633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.507017970833278, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6271624084674087, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6573296982757693, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0081617121736504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.340962346530066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.435174428255072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2945915461378816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5819054608698382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26122075275860407, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3854849316931215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2165106159529813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5047095094390981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8635052175767062, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8577275987029799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9314084215052717, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.010481055308347, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.058886058023754, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0527275563065566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2883924926276376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44819306081540633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7971261034292547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0700074370553907, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5051129753402661, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.28563323496581955, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.886571685382588, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.91653894749594, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7120350046899266, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.682251830594139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6184120418290511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19402873107816654, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2165106159529813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36866454575443797, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10261001251687607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8577275987029799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6403279533831261, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11647427245087205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9954069980141274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0527275563065566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2883924926276376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44819306081540633, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1481495332315867, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4635929369913552, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6573296982757693, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0081617121736504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.340962346530066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.435174428255072, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0296627902122049, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9442322274613146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9940225588815821, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.764138017453613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2165106159529813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5047095094390981, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6604828919846824, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8577275987029799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1428803928921807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08514085307372166, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.979202610581356, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0527275563065566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2883924926276376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8222051855365253, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7007852933146497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.29063844158622076, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1774298870477362, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4873865075132648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8740742919144031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27006630691601585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24949483029390468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.484746466558815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5660517218311882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.041455654845742984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.239937772810654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.098211339909114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1266626809447757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5129152470494517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5344986076628682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8785241357055145, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: -1.2377885079743551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7242677836516205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47443760000762536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8669893195133969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24949483029390468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34616533192109467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15439542658872862, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4706513711659419, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9449405554462293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4436431986219262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5980830552158114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5309683548632234, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.197617723194484, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04537493905200074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.989733625850356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.324845449031955, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.198492989187528, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8347297162453022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7879611455127974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06174588539779391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6166638510495905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03560059545214278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37767004056207654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.819085123926637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5660517218311882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.041455654845742984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.239937772810654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.098211339909114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1266626809447757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.4064443042624584, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5129152470494517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.717177930729551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2298964313213154, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3429087466638787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8785241357055145, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2346445586118358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8618290997832474, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8669893195133969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03560059545214278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24949483029390468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06814055164423177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.041455654845742984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4436431986219262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.098211339909114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5831517102757495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8870024679918889, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.989733625850356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.45354179844036, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8740742919144031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7959372792552513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6715764868764196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24949483029390468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.288512056173032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5660517218311882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0024228226923826493, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4436431986219262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5980830552158114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5831517102757495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04537493905200074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.989733625850356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36275983034904324, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.760266141469378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4886014132306116, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0543015278128764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1911212520693355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2099100708819326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.157549435678356, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24949483029390468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.9492422396358045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5660517218311882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14166391606157241, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.494811033630026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.239937772810654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.098211339909114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4221707201875835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6236594192375, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0013470205596957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3216780177666176, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5344986076628682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.556145561474888, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47443760000762536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8669893195133969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24949483029390468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4455751551261151, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.041455654845742984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.368296018349461, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4436431986219262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5980830552158114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5831517102757495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04537493905200074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.989733625850356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26320611268185684, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1512949068831606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8651741957515047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.2336761291658984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8740742919144031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3880182734269635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03560059545214278, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24949483029390468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.114183805336579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5660517218311882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.041455654845742984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.239937772810654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.098211339909114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1266626809447757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2414135795956305, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5129152470494517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9432723235273952, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8347297162453022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8882810866712917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7058097445884495, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27006630691601585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3222099880055567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.185602809969263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5660517218311882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21175965010272785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.9481230587958, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.239937772810654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.098211339909114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1266626809447757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8870024679918889, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.606404024484888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5344986076628682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8785241357055145, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47443760000762536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8669893195133969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26392427418865244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24949483029390468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.34616533192109467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.157681638108413, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.041455654845742984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2759328832019443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4436431986219262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5980830552158114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5831517102757495, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04537493905200074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.989733625850356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09646906437620584, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4873865075132648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4509528979474097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1657379407423034, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3846068575503735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.24635609076510756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24949483029390468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.484746466558815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5660517218311882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4468034782064609, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9508829377787826, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.098211339909114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1266626809447757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5723041337778028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5129152470494517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3521579113639015, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4873865075132648, enabled: false}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8740742919144031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5825737113969761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0561015729767795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.484746466558815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.823312621144905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7131074191692515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.432909095166988, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.89199948132956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.098211339909114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1266626809447757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5129152470494517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2576618737317673, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26320611268185684, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8347297162453022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8651741957515047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1062055890166753, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5104685839481583, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6127392679285494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3274590190535178, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14026477487867467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.114183805336579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5660517218311882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.041455654845742984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.239937772810654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.098211339909114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1266626809447757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8870024679918889, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4873865075132648, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8740742919144031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27006630691601585, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7754678203955649, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.484746466558815, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5660517218311882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.041455654845742984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.239937772810654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.098211339909114, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1266626809447757, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6172545273794232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8273742464947949, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9438326900519709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17387874490305089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5639154290496176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4622574346216621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09037525531172158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08202401377911639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2422940361184938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.202286107106369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5918915670382658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5056892070574205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0881307972827532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.056567256882344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.043526259718303595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13859989106555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2136665057907006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2791498742169415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8529567690196763, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 0.40701355205299616, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -1.6323341950519172, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2427629931198716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.42634643590392984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5639154290496176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0403758657461421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5162086007214586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0791806761138508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2422940361184938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.202286107106369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5918915670382658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1759831927609947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8547379891207836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1806239580457834, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.043526259718303595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13859989106555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2136665057907006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3557414657405332, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5175036329978886, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 0.40701355205299616, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -2.5079152278413908, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.776856797629603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17387874490305089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.736846856832379, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39975377101887655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09037525531172158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08202401377911639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.41579434029689477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.202286107106369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5918915670382658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5056892070574205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.083243852669111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.056567256882344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5382988959522499, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.043526259718303595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13859989106555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.367485303889534, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2791498742169415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2862899669478125, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 0.40701355205299616, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -1.6323341950519172, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9438326900519709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17387874490305089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9236317268987898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4622574346216621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09037525531172158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08202401377911639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2422940361184938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.202286107106369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9889562047900617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5918915670382658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5056892070574205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1361907097804795, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.056567256882344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.28375613946904155, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6299138373457239, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.297762144985898, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17605940109432355, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8529567690196763, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 0.14587211721806054, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -1.6323341950519172, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.720940109143823, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6942525819261521, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.379309942295869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4622574346216621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7511996723703123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08202401377911639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4305693748952906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33994557830955285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5918915670382658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5056892070574205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0881307972827532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3377065205005259, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.043526259718303595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13859989106555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2136665057907006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8582798801217056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8529567690196763, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: -0.18837727209748156, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -2.1431360917728934, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7856970121943323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.001701372322824, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5639154290496176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4622574346216621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09037525531172158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08202401377911639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2422940361184938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.202286107106369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9200631965416299, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5056892070574205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1676585788776124, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.056567256882344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.043526259718303595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13859989106555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2136665057907006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2791498742169415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.164663868675937, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 0.40701355205299616, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -1.6323341950519172, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9438326900519709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17387874490305089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.379309942295869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4622574346216621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1008316966780218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08202401377911639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0598124615326596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1262093734408034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5769843048189398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30550636395773845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0881307972827532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.056567256882344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6210074637132903, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13859989106555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2136665057907006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8582798801217056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8529567690196763, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 0.40701355205299616, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -1.6323341950519172, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32101852292016597, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2023873560652034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5639154290496176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4924004916021445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09037525531172158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3128053321789914, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2422940361184938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.202286107106369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5918915670382658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7040311365326759, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0881307972827532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.056567256882344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5467553271606811, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13859989106555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2136665057907006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2791498742169415, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8529567690196763, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 0.2345793594255786, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -1.6323341950519172, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9438326900519709, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17387874490305089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.1956542757535766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0403758657461421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09037525531172158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7921988690292694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1634618922386852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8485705509188184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0692519220873096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6301555228654308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5962213259580669, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.706641125585535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8547379891207836, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3840913881521488, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.043526259718303595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13859989106555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2136665057907006, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10292341327605464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8529567690196763, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 0.40701355205299616, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -1.2224617458998912, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8914285619178244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17387874490305089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.747740998339717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7681936711293538, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.421750666211498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08202401377911639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0598124615326596, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1262093734408034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5769843048189398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7015253376191644, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0881307972827532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2420028240989556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7345813150510931, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13859989106555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1103960465373115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8582798801217056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8529567690196763, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 0.40701355205299616, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -1.1103447237959685, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9329803777341091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17387874490305089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.379309942295869, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.306029839328788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.421750666211498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08202401377911639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.789657806008342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1262093734408034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5918915670382658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.30550636395773845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48835809567964505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.056567256882344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.043526259718303595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03232924493092629, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8748735410574413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8582798801217056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8529567690196763, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 0.40701355205299616, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -1.9628243270258385, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24097057218966778, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17387874490305089, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0621112894884477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2231532897816504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09037525531172158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08202401377911639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2422940361184938, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1488645300666276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.202286107106369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5918915670382658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.706641125585535, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.069875199881269, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.056567256882344, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10690412774742053, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.043526259718303595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13859989106555884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2989794114463447, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10292341327605464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8529567690196763, enabled: true}
      - {innovation: 28, source: 1, target: 13, weight: 1.0967453468429256, enabled: true}
      - {innovation: 29, source: 13, target: 5, weight: -1.6323341950519172, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6545295467701746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.920495167555456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6503342440392126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0143221952703887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12668425354724722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8189854094311464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8037813923008583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353525680505355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7372024782172876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.106079233964014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2749367530727729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.734692369967869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6574393681950725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7416449792858506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.325186442118837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.053150256487006886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04131463691417841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.922161475466024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.254852962895737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18092609454875563, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.802106738751406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.920495167555456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6503342440392126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0143221952703887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12668425354724722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5118149437027708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8037813923008583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353525680505355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7372024782172876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5432312465616174, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4008853922205452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.734692369967869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6574393681950725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7416449792858506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.537699364442451, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.053150256487006886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.044085953638835405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3006194522642365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.254852962895737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.442586098650324, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.02763173622529, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.920495167555456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8973625571451089, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0143221952703887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12668425354724722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5118149437027708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8037813923008583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353525680505355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7372024782172876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.106079233964014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4008853922205452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.147102083079411, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6574393681950725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7416449792858506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3667056884118547, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11708825185284183, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04131463691417841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.922161475466024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.254852962895737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6495359929870705, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.746625260651624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.920495167555456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43328767481751496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0143221952703887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12668425354724722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8189854094311464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24688201469241766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353525680505355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7372024782172876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0448475575623013, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2749367530727729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.734692369967869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6574393681950725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7416449792858506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.261153118890452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.053150256487006886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04131463691417841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9758535371411998, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.0054912926501367, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5079984250255832, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6545295467701746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6381550281411643, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6503342440392126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6285324368033987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12668425354724722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.529388549454747, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2497596170049545, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353525680505355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7372024782172876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.106079233964014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05304682737919442, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.734692369967869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2389664510234777, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7416449792858506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.325186442118837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.053150256487006886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5104739341620939, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1258675080472123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.254852962895737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18092609454875563, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6545295467701746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.920495167555456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6503342440392126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0143221952703887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20604918716876341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8189854094311464, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31384863946023644, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.826231134347211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7372024782172876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0075111576708249, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10963973628771737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.734692369967869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6574393681950725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47694109080187913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.325186442118837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15347029214870148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04131463691417841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.922161475466024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.254852962895737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11271550801270336, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.838003290826655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.920495167555456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5701466772141585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5880084382067947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12668425354724722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5118149437027708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8037813923008583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353525680505355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7372024782172876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.106079233964014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3417743398623836, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.734692369967869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6574393681950725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7416449792858506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.325186442118837, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.053150256487006886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5699743509648538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3006194522642365, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.254852962895737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5732216923294741, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1692298624469064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.920495167555456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6503342440392126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0143221952703887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12668425354724722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5118149437027708, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9550231640948625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353525680505355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7372024782172876, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.106079233964014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2749367530727729, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.734692369967869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6574393681950725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7416449792858506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9036138028643026, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.053150256487006886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04131463691417841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.922161475466024, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.254852962895737, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.44014983413849385, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.802106738751406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.436555263560172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6503342440392126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0143221952703887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3973603323274204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.36700042083787326, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8037813923008583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.353525680505355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35253102845754136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.106079233964014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4008853922205452, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.734692369967869, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1218566481367953, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7416449792858506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3964011855231313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.053150256487006886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04131463691417841, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.874755878902032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4107565239421298, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.44014983413849385, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3156455514919989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9539307692877652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.655169084836352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7763050706004524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2161059367666076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203342808156648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0637650277520283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5924092126057104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5433626402110705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5497888052089701, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.099117338297506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7436081619431818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03120236162696799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2313414022908251, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18448491256754784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5742531122107084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6533056642915411, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3156455514919989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8585988093266164, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.655169084836352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12852642436150385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.012803393251679, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39480043824689126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8685372125774807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5924092126057104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2810409505170113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5497888052089701, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.099117338297506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8689156470348611, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03120236162696799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5884991138512171, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5742531122107084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6533056642915411, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0678227033264373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8947441387269957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5179885975515273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4418533758714012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9842892498483529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.117360890042121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0637650277520283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5924092126057104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.521063012327547, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5433626402110705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6404498970220328, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9322550311629807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5955533010793539, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9030965105324613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03120236162696799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28629384614967024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.07115260995045289, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4581652905707197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4688235968246885, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3156455514919989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9539307692877652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7625833034069238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7763050706004524, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2688050485157207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1717397879001452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5932195115178922, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5976681872033629, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.411328374236838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5433626402110705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5497888052089701, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.099117338297506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5366521843268033, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8689156470348611, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2835869664912089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28629384614967024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5742531122107084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6533056642915411, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4860493292791994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4454492247889194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9539307692877652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.655169084836352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7488954293734305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6143003155740878, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5604548585333675, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0637650277520283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5924092126057104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5433626402110705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5497888052089701, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.895440074377695, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.011402314844115358, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7436081619431818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03120236162696799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2313414022908251, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18448491256754784, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5742531122107084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6533056642915411, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3156455514919989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9539307692877652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.655169084836352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7488954293734305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2688050485157207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04155306602632988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8685372125774807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9356693453820099, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2810409505170113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5497888052089701, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.099117338297506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8689156470348611, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23809010886063306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28629384614967024, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48351950718333914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6533056642915411, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3156455514919989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9539307692877652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.655169084836352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7488954293734305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2688050485157207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7158728480677424, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8685372125774807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8557221608560077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5401502513962115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.054155295144966975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3159933195792022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.778405348066767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03120236162696799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5884991138512171, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.36013283997282053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6533056642915411, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3156455514919989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9539307692877652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.655169084836352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7488954293734305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.567131836541733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8429540339583412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7897215643279962, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5761748360849179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.953132360946923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1134541009877816, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.270886312362359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.099117338297506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8104196474649147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11984550187939158, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2763637543816722, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5884991138512171, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4001887501836152, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4954569723655421, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3156455514919989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9539307692877652, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.655169084836352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7488954293734305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.567131836541733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203342808156648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0637650277520283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7345369103541329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.980374261823159, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9687933543005542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5497888052089701, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9322550311629807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7436081619431818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03120236162696799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0900122587003796, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8123312469952582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6589612657087476, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3156455514919989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8818235641637912, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.935364585962942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1680988812060824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.567131836541733, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203342808156648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8305836401365025, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5924092126057104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.2958856167553168, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5497888052089701, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.099117338297506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7436081619431818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03120236162696799, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5884991138512171, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.045579621507432, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8971510455307758, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05112480732807112, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.27240041111063656, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8947441387269957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.655169084836352, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7488954293734305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1509201396440918, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7203342808156648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.354134175429057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5924092126057104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5433626402110705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7665055991503843, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9322550311629807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7436081619431818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11952562598012997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2783263046009589, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5742531122107084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6533056642915411, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0986932494856996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641900167428722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0003638336179437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38011917911459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1983185621324317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.534456656525769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2545227020650596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.704917916722366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3773928652963499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.51326860435982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41650280898814024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3176142394237194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03113399736455369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2571089557587927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8033964243411649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9079400171183861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8528260240599992, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0986932494856996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641900167428722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0003638336179437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38011917911459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14672736485564303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1983185621324317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.534456656525769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2545227020650596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0804188400268519, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.51326860435982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3345605233728377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5463347543883708, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1859826605261588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2571089557587927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8033964243411649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9079400171183861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.150327590978257, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5454187071017333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05835869794736315, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0003638336179437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38011917911459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1983185621324317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.534456656525769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2545227020650596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21337214779251684, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3912735149691613, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.51326860435982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41650280898814024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2319748906021295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1859826605261588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3169669528452579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0335181682958658, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9079400171183861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6418113880354723, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0986932494856996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9930188815663251, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0003638336179437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5530623291717508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18001764436409876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8615231488105048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.8116279603807226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2545227020650596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.1698972530392515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3773928652963499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5737985833155079, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41650280898814024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3176142394237194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03113399736455369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2571089557587927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8033964243411649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30885775646558356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0185950157357957, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0986932494856996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3808592711332454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0003638336179437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7985365476581174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5973102918202353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1983185621324317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.534456656525769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9074454400416183, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.051235786848688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25971126660132227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32942707472945254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07062156191177493, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41650280898814024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8530296096070638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1859826605261588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3169669528452579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2698586624299736, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05561994948593618, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8528260240599992, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0986932494856996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641900167428722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0003638336179437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38011917911459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.163666910275823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.534456656525769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9607370765755894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.4568697253394705, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06261215420693297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.51326860435982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.630581249239978, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4284661267208687, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1859826605261588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0552794369656286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8033964243411649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9079400171183861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8528260240599992, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0986932494856996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641900167428722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.0668948069526545, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38011917911459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1983185621324317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.1688777063858034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2545227020650596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3773928652963499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08576524118276718, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41650280898814024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.099793399639429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.08614766423237452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.9119741038165847, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8033964243411649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9079400171183861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8528260240599992, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0986932494856996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641900167428722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0003638336179437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38011917911459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1983185621324317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.534456656525769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.888355714793467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.579484327160028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3773928652963499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.51326860435982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6998031427286988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.150993645960634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03113399736455369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.057638068330475, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8033964243411649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9079400171183861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8528260240599992, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.580219340343484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641900167428722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0003638336179437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38011917911459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1983185621324317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.534456656525769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.50063380034267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.0235021311364445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25971126660132227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9579632079259619, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41650280898814024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9714707842136088, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6635037908578321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3169669528452579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8033964243411649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8017047992265638, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8528260240599992, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4998559449408766, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0986932494856996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641900167428722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.105559529103192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7985365476581174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8561878517946024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1983185621324317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.534456656525769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2545227020650596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.660778668539505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3773928652963499, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8796230058027317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20931037912683925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17313358115150512, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3176142394237194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03113399736455369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2571089557587927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8033964243411649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17490707857250642, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0534003149402063, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9561555099298702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0986932494856996, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641900167428722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0003638336179437, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9523697822805686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1983185621324317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.534456656525769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2545227020650596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.249878634380097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.51326860435982, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6845443471095913, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9501102932257486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7592028137956934, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3169669528452579, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8033964243411649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9079400171183861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.11681855327376889, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.407626036597528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641900167428722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48659771303425925, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7558872679015052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17008809109762363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6368826874377653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.534456656525769, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.055647845506728, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.704917916722366, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25971126660132227, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5031706565712548, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41650280898814024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3176142394237194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8162072015809466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2571089557587927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6635855103167695, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9079400171183861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8528260240599992, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.347606073924411, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8641900167428722, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0501189131916804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7985365476581174, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4524842349087683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39563193258339047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.757315786595532, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2545227020650596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 6.280799849564123, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5399841840825537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.451382614546775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41650280898814024, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3176142394237194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03113399736455369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2571089557587927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9623805442469091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24308213030297343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0534003149402063, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -5.247811766237139, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.711302797858985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18429146373065441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7063793530446079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9795236394220003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3878278812061486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.016783065569745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.214225437978241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1919869289168755, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4950743995670837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.214845274756596, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2706355522306327, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07783803820106239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4659433794024193, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5317300052782468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.711302797858985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25087110077055325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0759487221870887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3060178266135014, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3878278812061486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.016783065569745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.893801875728907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.054062813764033685, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43791071618945665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.058580301422087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12716333365507393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07783803820106239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0790531038602897, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.711302797858985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25087110077055325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8984046510084314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9795236394220003, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6994284671243085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3878278812061486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.016783065569745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.214225437978241, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5124897814358438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43791071618945665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.140230585960726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12716333365507393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5134240573735575, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07783803820106239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9826666499437953, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6665491254257587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7708936980455994, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8984046510084314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8687335351158585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3878278812061486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.016783065569745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.086249945371141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1919869289168755, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43791071618945665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.140230585960726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12716333365507393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21322869638509873, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0747381204122135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25087110077055325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8984046510084314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5613893104105327, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6335965954107218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3878278812061486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.016783065569745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.56638693336072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1919869289168755, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43791071618945665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9127365824084134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.140230585960726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3645197664122515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07783803820106239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4537415507063295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16780601454919952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7758006827809492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7115622440178674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9467514658104754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.375678414262937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6679734842893873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013964531257261381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8224596196193246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06530045625852432, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5335367347317507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.805016443887141, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20506007233708037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6551503721426262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.124281218705854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18172955581511457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7298828380577154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8322242312724862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9227850560433095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9292882862385896, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26314535510424686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0282532046621427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2774405492672645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7115622440178674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6864924805680582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06616681980990635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0962378306979783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013964531257261381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8224596196193246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5488572338842039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33610863168052496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3060238477569248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20506007233708037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.129662717324861, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.124281218705854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18172955581511457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7298828380577154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8322242312724862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4010246123494254, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.692947165231232, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26314535510424686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0282532046621427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7758006827809492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7115622440178674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.320118071480937, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.375678414262937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.539999219826461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013964531257261381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.373832106100149, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5488572338842039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33610863168052496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4683304652318099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20506007233708037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.36746908673195944, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0985063159661879, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18172955581511457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7298828380577154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8322242312724862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9227850560433095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6949634879488957, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26314535510424686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9465544051962476, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41633923416634006, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2119940914691329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8591208572630105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4237178765585622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.539999219826461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013964531257261381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.012966937215305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5488572338842039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.33610863168052496, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3060238477569248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20506007233708037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6551503721426262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0110678571373977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.468880716849248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7298828380577154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4968427391764958, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9227850560433095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6611930107111965, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.26314535510424686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4359853654421606, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7758006827809492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.800871424223554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6864924805680582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.375678414262937, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.539999219826461, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.013964531257261381, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8224596196193246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5488572338842039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7630506328914064, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8638549846400203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20506007233708037, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6551503721426262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.124281218705854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9809494249507409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7298828380577154, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8322242312724862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9227850560433095, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.193736773676397, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0004334401277353, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3888787988658493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8726825530835367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.920133343705908, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6201950510116941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.686611140589343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3684996994869363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2071560362379068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3025774288522856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.437941520523994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43848412926450625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0889257725449577, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.377966127655059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8726825530835367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9403332495612435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0376580574833985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3684996994869363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17236766751715688, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3025774288522856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15646114390338467, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.377966127655059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5436769775614632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8811758344723821, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8044355805580891, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6201950510116941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3684996994869363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2071560362379068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3200360283678543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.598673385490961, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8375489078570104, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.377966127655059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8726825530835367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6201950510116941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3684996994869363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2071560362379068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3025774288522856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43848412926450625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.340992528507281, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.887231902236891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.377966127655059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8726825530835367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6870717742806058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29706207172673593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.939028192427232, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3684996994869363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2071560362379068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3025774288522856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.2748094005974857, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43848412926450625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0478071939285423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.377966127655059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7900149300504604, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4391307828678548, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8726825530835367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4629874378823642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3684996994869363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.51498845942571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3025774288522856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0863061113129293, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43848412926450625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.377966127655059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1769017730683295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5851156625310718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6201950510116941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.959283604661917, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9059029301662314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2071560362379068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3025774288522856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43848412926450625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7796546305650933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8019117362946766, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.60776779562941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9016801599130511, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6201950510116941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2835969140707187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.105986663487194, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2071560362379068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.3373105141546247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43848412926450625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9151979046041023, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.377966127655059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.481985456351537, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8726825530835367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6201950510116941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.0020206461641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3684996994869363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17009000616041622, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3025774288522856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43848412926450625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1159964202100203, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.377966127655059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7379586708960946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4083398725779043, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8726825530835367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6201950510116941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.407183161535451, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25157903293005035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2732293374869257, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2071560362379068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3816297608968251, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2892215426728322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9124229321700392, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2685416057310932, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1125164525527826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8457116187594997, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9030875282204591, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3684996994869363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2071560362379068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3025774288522856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1035820515084383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.488979269780344, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.377966127655059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8726825530835367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6201950510116941, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0447378664563765, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3684996994869363, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2071560362379068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.28985884023304975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43848412926450625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1417823161006604, enabled: true}
species:
  - id: 129
    best_fitness: 5.0138959490499175
    last_improved: 91
    created: 83
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10066, 10078, 10079, 10080, 10081, 10082]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.607211672932449, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3349438089814072, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.25087110077055325, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.2372376932635285, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.2737038953677977, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.000309834847408, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.634988913357293, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 6.038981185220847, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8254734130813209, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.9539166026373819, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9126079072412074, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9239365121494612, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.28834564143420366, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8067766854350018, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.125571755623409, enabled: true}
  - id: 131
    best_fitness: 1.6898265817498626
    last_improved: 90
    created: 85
    members: [10012, 10013, 10014, 10015, 10016, 10017, 10018]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.0081617121736504, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.340962346530066, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.435174428255072, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2945915461378816, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7097231433498101, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5903573094233506, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.19402873107816654, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2165106159529813, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5047095094390981, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.10261001251687607, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8577275987029799, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.7205188289141418, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.010481055308347, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2078391503171897, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.0527275563065566, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.2883924926276376, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.44819306081540633, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7971261034292547, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6271624084674087, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.401107537309806, enabled: true}
  - id: 137
    best_fitness: 1.6898265817498626
    last_improved: 95
    created: 86
    members: [10019, 10020, 10022, 10023, 10024, 10025, 10028, 10032]
    representative:
      id: 9930
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.89324609347822, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.508406164622107, enabled: false}
        - {innovation: 2, source: 2, target: 5, weight: -0.7209711074899443, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4247417687273831, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4863384173306624, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.535052277967854, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.868145568360192, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6082302455901745, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.34616533192109467, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.22422579929523345, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.041455654845742984, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.311510250453679, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.239937772810654, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1488919236882855, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.5831517102757495, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.9338581073180225, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6870995669172246, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.0247348469343045, enabled: true}
  - id: 144
    best_fitness: 1.6898265817498626
    last_improved: 96
    created: 93
    members: [10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044]
    representative:
      id: 9944
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
        - {id: 13, kind: hidden, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9438326900519709, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.17387874490305089, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.5639154290496176, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4622574346216621, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.09037525531172158, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.08202401377911639, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.2181020157743374, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.5940431119115999, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5591515111562497, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.1158940611547274, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.1328393723327873, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5056892070574205, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0881307972827532, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.056567256882344, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4975211720501965, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.043526259718303595, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.004244088158690873, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2136665057907006, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2791498742169415, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0195657036128196, enabled: true}
        - {innovation: 28, source: 1, target: 13, weight: 0.40701355205299616, enabled: true}
        - {innovation: 29, source: 13, target: 5, weight: -1.6323341950519172, enabled: true}
  - id: 147
    best_fitness: 1.6898265817498626
    last_improved: 96
    created: 94
    members: [10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053]
    representative:
      id: 9952
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.802106738751406, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.920495167555456, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6503342440392126, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.0143221952703887, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.12668425354724722, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5118149437027708, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8037813923008583, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.353525680505355, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7372024782172876, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.106079233964014, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4008853922205452, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.734692369967869, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6574393681950725, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7416449792858506, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.325186442118837, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.053150256487006886, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.04131463691417841, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3006194522642365, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.254852962895737, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.44014983413849385, enabled: true}
  - id: 148
    best_fitness: 1.6898265817498626
    last_improved: 95
    created: 95
    members: [10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064]
    representative:
      id: 9959
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3156455514919989, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9539307692877652, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.655169084836352, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1333596389468656, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1589901480534244, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7203342808156648, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0637650277520283, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5924092126057104, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5433626402110705, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.5497888052089701, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.645423827060139, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9540671780487844, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7436081619431818, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.03120236162696799, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.28629384614967024, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6252033396634404, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5742531122107084, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6533056642915411, enabled: true}
  - id: 152
    best_fitness: 1.6898265817498626
    last_improved: 97
    created: 97
    members: [10065, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077]
    representative:
      id: 9989
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8620692580936731, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3915818476902833, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3217654255707023, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.891235975869941, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.38011917911459, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.1983185621324317, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.9660127584956291, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.2545227020650596, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 6.084227508592236, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3773928652963499, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1330443917278095, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.51326860435982, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.41650280898814024, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3176142394237194, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.03113399736455369, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2571089557587927, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4141975877595192, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4806182543238418, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.8528260240599992, enabled: true}
  - id: 154
    best_fitness: 0.4910107469561209
    last_improved: 99
    created: 99
    members: [10083, 10084, 10085, 10086, 10087]
    representative:
      id: 9905
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.26314535510424686, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0282532046621427, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.7758006827809492, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7115622440178674, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6864924805680582, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.375678414262937, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.539999219826461, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.013964531257261381, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8224596196193246, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5488572338842039, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.33610863168052496, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3060238477569248, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.20506007233708037, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6551503721426262, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.124281218705854, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.18172955581511457, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7298828380577154, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8322242312724862, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.9227850560433095, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6949634879488957, enabled: true}
  - id: 155
    best_fitness: 1.6898265817498626
    last_improved: 99
    created: 99
    members: [10021, 10026, 10027, 10029, 10030, 10031, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.2694648306928036, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.377966127655059, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9320487725552976, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.587042231951514, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1164744063719254, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8726825530835367, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9971287386172132, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.0882497556425394, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6201950510116941, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 5.857993442315866, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1130821863165021, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.22319479778946721, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -4.450206648013776, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.3684996994869363, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2071560362379068, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.3025774288522856, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.6759815233805968, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.43848412926450625, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.395178518448813, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0876075973905786, enabled: true}
champion:
  fitness: 5.0138959490499175
  generation: 91
  genome:
    id: 9142
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.739138346732134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3349438089814072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25087110077055325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2372376932635285, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.423125332184209, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.029051501425054083, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3257806316489318, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.518417327205603, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1215705986964015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 5.304482132380377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8254734130813209, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.294047866467975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09541511605808672, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6180358544410616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3047949638459313, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12716333365507393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7032930249667482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24358383310880471, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.872549482857394, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8689146898651041, enabled: true}
history:
  - [0, 0.5709346331857201, 0.02967927891368191, 0.11787844442156245, 0, 62, 4, 6, 20, 0]
  - [1, 0.654455971670393, 0.06506011137471752, 0.16968697450110287, 0, 140, 4, 6, 20, 0]
  - [2, 1.6898265817498626, 0.38535330799493445, 0.2888650207130494, 0, 278, 6, 6, 20, 0]
  - [3, 1.6898265817498626, 0.27458943133663377, 0.3051738395912497, 0, 368, 5, 6, 20, 0]
  - [4, 1.6898265817498626, 0.37433555283020503, 0.3036709094026936, 0, 468, 4, 6, 20, 0]
  - [5, 1.6898265817498626, 0.31123552038123586, 0.2929242776390571, 0, 500, 4, 6, 20, 0]
  - [6, 1.6898265817498626, 0.3722790184466001, 0.3498116944086143, 0, 600, 5, 6, 20, 0]
  - [7, 1.6898265817498626, 0.40776517247808286, 0.34895864318714254, 0, 700, 5, 6, 20, 0]
  - [8, 1.6898265817498626, 0.48506881381544537, 0.4541013731946651, 0, 800, 5, 6, 20, 0]
  - [9, 1.6898265817498626, 0.4782242008512212, 0.4621001526168346, 0, 900, 6, 6, 20, 0]
  - [10, 1.6898265817498626, 0.49530457088169366, 0.49735979468868446, 0, 1000, 6, 6, 20, 0]
  - [11, 1.6898265817498626, 0.7175444626798145, 0.5194256425111271, 0, 1100, 7, 6, 20, 0]
  - [12, 2.687064237360535, 0.5493938596295359, 0.49090726045177824, 0, 1253, 8, 6, 20, 0]
  - [13, 2.687064237360535, 0.5447993852924945, 0.48331080750317834, 0, 1309, 8, 6, 20, 0]
  - [14, 2.687064237360535, 0.5116018340248242, 0.4389358796818144, 0, 1410, 8, 6, 20.01, 0.01]
  - [15, 2.687064237360535, 0.509365728060558, 0.5294309653805109, 0, 1515, 8, 6, 20, 0]
  - [16, 2.687064237360535, 0.47147019278736857, 0.47932462003312615, 0, 1613, 9, 6, 20, 0]
  - [17, 2.687064237360535, 0.5844478001861836, 0.602344954801514, 0, 1714, 9, 6, 20, 0]
  - [18, 2.687064237360535, 0.5787666659367298, 0.5723337176990649, 0, 1816, 9, 6, 20.01, 0.01]
  - [19, 2.687064237360535, 0.6058350644214802, 0.5286623588869406, 0, 1908, 9, 6, 20, 0]
  - [20, 2.687064237360535, 0.6477119514160772, 0.6217308487023334, 0, 2000, 8, 6, 20, 0]
  - [21, 2.687064237360535, 0.645544155590858, 0.6027341559351631, 0, 2100, 7, 6, 20, 0]
  - [22, 2.687064237360535, 0.5466642008351792, 0.550746091380778, 0, 2279, 9, 6, 20, 0]
  - [23, 2.687064237360535, 0.6752316337202098, 0.5863524298448896, 0, 2360, 14, 6, 20, 0]
  - [24, 2.687064237360535, 0.6857316397997877, 0.5937410364545076, 0, 2445, 18, 6, 20, 0]
  - [25, 2.687064237360535, 0.7578131515299371, 0.6365246156409706, 0, 2522, 12, 6, 20, 0]
  - [26, 2.687064237360535, 0.6162602539313272, 0.5743863867758273, 0, 2656, 14, 6, 20, 0]
  - [27, 2.687064237360535, 0.72311139979928, 0.6022167955056589, 0, 2748, 12, 6, 20, 0]
  - [28, 2.687064237360535, 0.7065774068147426, 0.610877117095815, 0, 2823, 9, 6, 20, 0]
  - [29, 2.687064237360535, 0.6663324452222145, 0.6342289620828837, 0, 2924, 9, 6, 20, 0]
  - [30, 2.687064237360535, 0.7022519316001679, 0.6738548895476086, 0, 3033, 10, 6, 20, 0]
  - [31, 2.687064237360535, 0.7152437570252229, 0.6182739066479821, 0, 3116, 10, 6, 20, 0]
  - [32, 2.687064237360535, 0.8767335223429253, 0.6943688849406979, 0, 3213, 9, 6, 20, 0]
  - [33, 2.687064237360535, 0.8326887361496298, 0.7379130151895648, 0, 3312, 9, 6, 20, 0]
  - [34, 1.6898265817498626, 0.7473031933658182, 0.6748751715163074, 0, 3400, 10, 6, 20, 0]
  - [35, 1.6898265817498626, 0.8210925449616022, 0.6440510052170623, 0, 3500, 10, 6, 20, 0]
  - [36, 1.6898265817498626, 0.8813734862085545, 0.6503863535507826, 0, 3600, 8, 6, 20, 0]
  - [37, 1.6898265817498626, 0.8416094092402142, 0.6574114084871797, 0, 3700, 6, 6, 20, 0]
  - [38, 1.6898265817498626, 0.6406987825891646, 0.6690981598091059, 0, 3800, 6, 6, 20, 0]
  - [39, 1.6898265817498626, 0.8891889289948331, 0.6909604587424012, 0, 3900, 6, 6, 20, 0]
  - [40, 1.6898265817498626, 0.8250921951347095, 0.7103887250272622, 0, 4000, 6, 6, 20, 0]
  - [41, 1.6898265817498626, 0.832589410568346, 0.691904552035036, 0, 4100, 9, 6, 20, 0]
  - [42, 1.6898265817498626, 0.746683893061238, 0.6831263519176254, 0, 4200, 8, 6, 20, 0]
  - [43, 1.6898265817498626, 0.839178765756295, 0.6496268097408812, 0, 4300, 9, 6, 20, 0]
  - [44, 1.6898265817498626, 0.8608444376267707, 0.6479257792380768, 0, 4400, 8, 6, 20, 0]
  - [45, 1.6898265817498626, 0.8779407897328158, 0.6920580406988791, 0, 4500, 7, 6, 20, 0]
  - [46, 1.6898265817498626, 0.9090158911837954, 0.6863589865201508, 0, 4600, 11, 6, 20, 0]
  - [47, 1.6898265817498626, 0.7851185649260931, 0.7011013993286503, 0, 4700, 8, 6, 20, 0]
  - [48, 1.6898265817498626, 0.9325376152094691, 0.6682110254626105, 0, 4800, 7, 6, 20, 0]
  - [49, 1.6898265817498626, 0.7802604029476146, 0.6999103991379642, 0, 4900, 7, 6, 20.01, 0.01]
  - [50, 1.6898265817498626, 0.7101157470818984, 0.6534883073815116, 0, 5000, 6, 6, 20, 0]
  - [51, 1.6898265817498626, 0.8513604146437269, 0.6455171517730351, 0, 5100, 7, 6, 20, 0]
  - [52, 1.6898265817498626, 0.6934011773587463, 0.6392277343866669, 0, 5200, 6, 6, 20, 0]
  - [53, 1.6898265817498626, 0.924158951839429, 0.6788449247634804, 0, 5300, 9, 6, 20, 0]
  - [54, 1.6898265817498626, 0.8828594018368722, 0.665655639168676, 0, 5400, 7, 6, 20, 0]
  - [55, 1.6898265817498626, 0.9355965226962671, 0.6723130693251786, 0, 5500, 7, 6, 20, 0]
  - [56, 1.6898265817498626, 0.6803574040716481, 0.6841322965377603, 0, 5600, 10, 6, 20, 0]
  - [57, 1.6898265817498626, 0.844746822660939, 0.6170241095839993, 0, 5700, 8, 6, 20, 0]
  - [58, 1.6898265817498626, 0.666012696629631, 0.6627647974753603, 0, 5800, 7, 6, 20, 0]
  - [59, 1.6898265817498626, 0.7498469142783692, 0.6568974077570024, 0, 5900, 7, 6, 20, 0]
  - [60, 1.6898265817498626, 0.7639243112792176, 0.7046882815461588, 0, 6000, 10, 6, 20, 0]
  - [61, 1.6898265817498626, 0.6902996488449398, 0.6730671451700847, 0, 6100, 10, 6, 20, 0]
  - [62, 1.6898265817498626, 0.7442153744051373, 0.6111350747322273, 0, 6200, 7, 6, 20, 0]
  - [63, 1.6898265817498626, 0.7103714499467609, 0.614246634860131, 0, 6300, 8, 6, 20, 0]
  - [64, 1.6898265817498626, 0.7534528215021586, 0.6644979151313408, 0, 6400, 11, 6, 20, 0]
  - [65, 1.6898265817498626, 0.8147839174518775, 0.6001544221116702, 0, 6500, 10, 6, 20, 0]
  - [66, 1.6898265817498626, 0.7905364333810614, 0.6432565370656492, 0, 6600, 10, 6, 20, 0]
  - [67, 1.6898265817498626, 0.88619462546237, 0.6367134041641437, 0, 6700, 9, 6, 20, 0]
  - [68, 1.6898265817498626, 0.7212544949535384, 0.5845029939538209, 0, 6800, 12, 6, 20, 0]
  - [69, 1.6898265817498626, 0.7427058296622089, 0.5672790361587551, 0, 6900, 13, 6, 20, 0]
  - [70, 1.6898265817498626, 0.6700385579529282, 0.5854837941480339, 0, 7000, 12, 6, 20, 0]
  - [71, 1.6898265817498626, 0.7984007594121227, 0.6182141665916784, 0, 7100, 14, 6, 20.01, 0.01]
  - [72, 1.6898265817498626, 0.7615962515368273, 0.6014193064692608, 0, 7200, 16, 6, 19.99, 0]
  - [73, 1.6898265817498626, 0.7656687863764673, 0.6118247695806339, 0, 7300, 14, 6, 20, 0]
  - [74, 1.6898265817498626, 0.7023570254495684, 0.5795164501339021, 0, 7400, 14, 6, 20.01, 0.01]
  - [75, 1.6898265817498626, 0.8974328289218676, 0.6786791201481649, 0, 7500, 13, 6, 20.06, 0.06]
  - [76, 1.6898265817498626, 0.7370489156936234, 0.6165996450974945, 0, 7600, 10, 6, 20.05, 0.04]
  - [77, 1.6898265817498626, 0.795503100985317, 0.6741082202058762, 0, 7700, 12, 6, 20.05, 0.05]
  - [78, 3.7303238934140763, 0.7919738296086608, 0.7395770511479055, 0, 7818, 11, 6, 20.05, 0.05]
  - [79, 3.7303238934140763, 0.8565883840565647, 0.7226994801920293, 0, 7900, 11, 6, 20.05, 0.05]
  - [80, 3.7303238934140763, 0.8286284808375481, 0.6789572045780632, 0, 8000, 13, 6, 20.07, 0.07]
  - [81, 3.7303238934140763, 0.6684974023396731, 0.6535855886978309, 0, 8100, 13, 6, 20.09, 0.09]
  - [82, 3.7303238934140763, 0.7563289198127312, 0.6619003438229987, 0, 8200, 10, 6, 20.07, 0.07]
  - [83, 3.7303238934140763, 0.7334520441358018, 0.6830252769775531, 0, 8300, 9, 6, 20.02, 0.03]
  - [84, 3.7303238934140763, 0.7932013773455993, 0.6623384462393387, 0, 8400, 9, 6, 20.13, 0.13]
  - [85, 3.7303238934140763, 0.7346567738365293, 0.6788451220193291, 0, 8500, 10, 6, 20.11, 0.1]
  - [86, 3.7303238934140763, 0.7199712947254733, 0.6504972233624429, 0, 8600, 13, 6, 20.1, 0.1]
  - [87, 3.7303238934140763, 0.7403322957309131, 0.6664430416036627, 0, 8700, 13, 6, 20.07, 0.16]
  - [88, 3.7303238934140763, 0.6960544637737308, 0.6579923749991159, 0, 8800, 12, 6, 20.12, 0.15]
  - [89, 3.7303238934140763, 0.7206230562856066, 0.6887173814153207, 0, 8900, 11, 6, 20.06, 0.14]
  - [90, 3.7303238934140763, 0.7821889279719306, 0.6635456318508058, 0, 9000, 12, 6, 20.03, 0.08]
  - [91, 5.0138959490499175, 0.730899289328103, 0.7609201476252435, 0, 9142, 11, 6, 20.1, 0.15]
  - [92, 5.0138959490499175, 0.7259015347731638, 0.7561975106543346, 0, 9228, 9, 6, 20.09, 0.15]
  - [93, 5.0138959490499175, 0.7676705675764464, 0.7837176138063765, 0, 9349, 11, 6, 20.07, 0.1]
  - [94, 5.0138959490499175, 0.7867113173805498, 0.7511357656350984, 0, 9434, 11, 6, 20.32, 0.3]
  - [95, 5.0138959490499175, 0.7651263042913172, 0.6750960088217529, 0, 9530, 13, 6, 20.19, 0.21]
  - [96, 5.0138959490499175, 0.844306219889998, 0.7337505850518964, 0, 9616, 12, 6, 20.03, 0.17]
  - [97, 5.0138959490499175, 0.8915476843366325, 0.7622059197239481, 0, 9718, 11, 6, 20.11, 0.18]
  - [98, 5.0138959490499175, 0.8312742290558794, 0.7651692258569859, 0, 9808, 11, 6, 20.15, 0.13]
  - [99, 5.0138959490499175, 0.9946197587079598, 0.7509778701601232, 0, 9900, 10, 6, 20.15, 0.12]
# checksum e417bd64e66777d1
