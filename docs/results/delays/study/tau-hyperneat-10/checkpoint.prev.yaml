taugait_checkpoint: 1
generation: 27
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

rng: 3333542162903509880 10221266666342687849 14449143571894714841 10691014119284769131 7012268910361439038 7755617819268899461 12714067785879043922 4689916092078997044 15457142414693110245 1463567422405625116 2313584983919286487 4298325321495998219 10793630468675599044 3436046540100223148 15262871811110413008 1908135342446511914 10430532949904806331 9429690830909591375 12268793530102362586 6445748955281835091 10500286679926324936 11984454656472916764 9338814937524172116 3624239295429614108 409682498872293227 9587096387808461767 10220896297512490821 15929642864895562921 6496428993328176854 5997046679361176106 8872227232180245477 18008056310646872374 5835831217160266928 9273119161743083607 7024816902333287897 17297561060531403222 3817114091083532119 17559958547206951370 8987996136933708340 13595695141228551921 16107846529800938670 14403803632841807220 8221932171591844079 18398751853739408539 10604956977096908226 8916755174289846796 11679308485155835744 12249710065974450211 9067421655756948568 15342490595757323687 11864208143559051512 13780909779216390020 16429399462720885648 5869812678018002580 9083131570398435719 15952250005917842314 7273611400129500636 15788371642345959793 12072459234459784206 17925403141953672223 1988803831911612635 3262073175907102567 3566627776090248221 13697050961788822480 8650505418233484173 6514426904044584261 12677011047800162593 11766510222010046426 12329503021271541126 11277634164457024765 8749544138534009068 6332797847907860305 14362577673534928646 11382096771908114226 773227898388242298 14627631883794407598 605951723025728250 8562228844619028049 1752358062977420714 15398467202059949967 4937673777966092214 8940185883927615740 5721701209152917226 7749851925359429978 16161115411370600444 18279490933348599451 8423455583783453375 14692908568493562001 1422311417834084779 17594048567683286645 3979669888664511902 14436649311809695730 17973424578393736615 5283555288850511431 12711752004396429333 13942507626433115377 6565279972202000200 9439576318483531140 521440148538483107 18209775260150729226 2138323783434537250 5992239479466044138 1826505712482915954 6541936537382085759 14451474516590674396 14408412688909037227 325726265282553493 7332524006235197992 16557056363229896509 18051958807891093458 6489888578340320391 13544781483988890883 4176909544292703881 14433113477874368100 4356142541068613674 7480036061766572133 18243350871632124217 9254561830089015481 14754361350779687125 12613583958260722471 8239292897202952458 11592598795367343174 5080041054077110502 15077504428904486344 11548998774746676188 11730523013159328331 12053693203458690007 15334155533124856088 8267958776052355357 17374049539199079138 18164566935140153313 9032951054270956178 14884430474776755452 2134656457603646761 3779431828561659143 3685211185556207683 17519595493185399042 7356989119053719594 7287159066183194132 16861540931002389159 1348248365106530399 4973390005478340431 17464710306496832656 8707009567480927486 9344223376531049092 804805382151941566 9217509736718206240 4038902208286939054 16161897742430024221 5533093819026434324 4484297362995781638 12825973080416203651 10107245723705917518 16405952930313834552 14645048100230172141 6066657240701393641 3042026100816580854 3261660447038636732 5759073028373891024 14261943560577144860 7867735144837778450 6843676477262253820 5481859172035947346 8603976192379784761 6396511160988750017 5021588390012622258 10158987761955985330 7065176061305614738 8789642663614179625 6460498014652497854 8687195146089156009 4006248830510232998 1073938806353874087 9604632787924413828 12315644250829457955 4691036473924510128 8137794273627877380 3756404286606812566 12725566245196201641 8616182998025676097 6797516551314689756 8897691810807648818 6439543958840382531 1102247082294385361 8287184462897826665 12761957849370912481 4024763776951797853 4685706447940933234 16899693064034663260 9490952143167217286 14577872930541249323 18082164337184526037 10239952740059640919 4076629704921118535 8088032672055753024 12367440462197874042 17550501632194467809 17979130045061855855 11749801170124049083 12049131727863152854 9188082228099328845 11684572440469453938 4784863255669241628 15726921940546399520 16495406954111095548 5595854405036666209 7962256104864737194 14509052124665057149 18041261969612341682 1440999085152889347 13277924064282586739 16909763573032270049 4197883096185805658 9492260529682827904 17100160876313643699 6046700129687308957 2504504736867847304 13654999000513814482 11019146959656341578 17671889443307859798 13176783393667993790 9461343164475857947 7560874182724187300 7428027676449705547 2835936837381017664 16472099505109285569 12968802997788680247 10523584662633495752 4592977525964242672 12260671177770255016 8007271767702588371 1507635227051211799 6777403364596609278 7879588618228815669 8124870925965470302 520846962749542696 15613616565884398430 18109911603530640939 1014102116373131431 15809012384457747876 77168380761903824 14665750674945038303 3404332622177260311 9856201094839834649 14102070375060074947 10021765371294941163 7134632093287289889 17402749888122956600 3390891201937022493 9513116398174615116 16120023011676649173 8451293555810405421 7552284235031359098 7124932206092006580 3540674198326094281 9979251957421113653 943936417016761928 2613317072120017030 4764757851749194823 7314906201653698500 1243264852124184753 16114242201800304174 13026118953987320450 13125178267899283890 295036696302670324 2058236133249877431 2333690085938159086 1509890647144408688 15015471668856021930 2894029351848826663 9621688684834548857 15629666643074314436 17989481471281481790 15133757929339904373 7899417174619347906 2159973723158162389 6129395170175595845 16937098663572595111 962702416692570204 2793332373080175850 12261624815693635032 14394220685807203049 12260127868466630061 14126183311038091601 3899539179413019320 5349852876062832257 8643981693554635611 8381508369424717248 9218574216789278031 16604401852793674391 2200199695317539720 695987284065579683 13499731333961140670 16441682673644891570 8118724164922031512 12017836502446918077 16027471122256907358 2021813298548838522 16867958027014045860 12402267442936249899 13585155794082528623 1697694613411858382 3909522221886945887 17211410270265959231 11336375811521053894 2100720559976021904 15921168622599186071 8646674517721504631 9289208742789945821 4755437401917110343 7937111547570425007 1671659779155398485 14
next_genome_id: 2800
next_species_id: 52
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 9, 20], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 6, 21], [10, 7, 23], [11, 7, 25]]
  splits: [[0, 6, 9], [2, 7, 10], [4, 7, 11]]
genomes:
  - id: 2700
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268843073266224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3753898541037581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2365372151703573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3256194185681056, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.705518279500633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.008976073674134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44229628681004085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.105574477439671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9877110059279544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5577385050871866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1250193288332319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9916224046171807, enabled: true}
  - id: 2701
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0968933284609728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5598278424492544, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4097742668505057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9228997983581109, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5630455175562408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.463423963238968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9599258691143974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9660326687223648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1412322714823928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2702
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801153588857364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5113122284524834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43756499418512207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2778145259659568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7257369029428917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28253884559331666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7235986903137221, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4378106222871594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13656989468742076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0460525562536844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8877667436947423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.504023375643821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3847544439756854, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1559294251454115, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07811347271952679, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.566053250585447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3474698490367207, enabled: true}
  - id: 2703
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0968933284609728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.620598166508538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6994633093764784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8637968883532412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.021748088088474116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2741039169355144, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26354766170182153, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.908662609196258, enabled: true}
  - id: 2704
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5167766683548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3342926167492022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43756499418512207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0245841223521848, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.620598166508538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.445974436653223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5265542988573195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5231582988185555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8596488301564182, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2658420632835812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.805146840372763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07811347271952679, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3851132491405744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.908662609196258, enabled: true}
  - id: 2705
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7359168981576372, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3753898541037581, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9142016235300012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.705518279500633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1230885551768974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12587440321333687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8902447919002554, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0097079640064228, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.175243756193563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44778033578319654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5577385050871866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1188502690478823, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9916224046171807, enabled: true}
  - id: 2706
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6429779972398046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43756499418512207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3665979751559694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.123553311981757, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4933381409955344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8159318130978512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28253884559331666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9922158539263028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9789222086868195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5806516205252715, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4594625667389622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33044732092501516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0202427964462886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2658420632835812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1487609159860009, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.36320241941620546, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07811347271952679, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3851132491405744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3474698490367207, enabled: true}
  - id: 2707
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6121532577968711, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5113122284524834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15838658542409761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.784715155561294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.163778697795385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6047833119498234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5313318746640752, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21026761455908005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6994633093764784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1555372403125856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0153550347933604, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6803305961041293, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.805146840372763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.107412888781686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9696044539610975, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.68795864639607, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2708
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4531180210839332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9539999164989403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.660499006394668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.620598166508538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35287008325234076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6994633093764784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12510336158885438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3817355395691705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.521264510943604, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3426230010037328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2260860241992808, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5768454774734586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7107254150882336, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07730358612539112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.908662609196258, enabled: true}
  - id: 2709
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0968933284609728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.613094278757376, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.932928322174857, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5630455175562408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3330016009752137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18000671399294743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5307281878495104, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08314264314494284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8228325015405961, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4352246871862766, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8488957299910899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2710
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1149451590007664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9539999164989403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7370783380942669, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.660499006394668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.620598166508538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6047833119498234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2371596600302075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6994633093764784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7642543425614066, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.052556305581904696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1555372403125856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5397364094598682, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5735535895599961, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1855231545273677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5380546532355966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8472906692597155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9297908462487194, enabled: true}
  - id: 2711
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4531180210839332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6429779972398046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6134792823101458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9017893700554995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.620598166508538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4933381409955344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5168873410358301, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4378106222871594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5231582988185555, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7890272640174916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33044732092501516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0202427964462886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2658420632835812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2026773464753785, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23358922381615121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1455138321915377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1207243358022998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.7096780802510527, enabled: true}
  - id: 2712
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.604473203402954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8167865007452009, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1656745137338176, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19692132773582535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7949507588738484, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2533224838249135, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015358979566152897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.948063888534176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5781839510614315, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6805176906231004, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.400558328237563, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.940347014233841, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22011896004896414, enabled: true}
  - id: 2713
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6429779972398046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43756499418512207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3665979751559694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7469169257426254, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6961764294487168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44229628681004085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.105574477439671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.09243773828852803, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7807104415884383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9877110059279544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7772842197311526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5577385050871866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3851132491405744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07399442114926069, enabled: true}
  - id: 2714
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0816948446541995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4012899116133448, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3287474019710691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7912054450494415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2402536275033637, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5873347570171075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09817602531455005, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.028865974917176684, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0281343106014613, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.298537485785265, enabled: true}
  - id: 2715
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2477140905100084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7149554448809173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.016223816620301507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3201579762305202, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2402536275033637, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5873347570171075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7134558243147692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2825197656151526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5380546532355966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7746997184228313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 4.321658685282704, enabled: true}
  - id: 2716
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46575196993510937, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43756499418512207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3665979751559694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.188618232086302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12642482853415282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28253884559331666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4378106222871594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44719043202855935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4594625667389622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11175001004305252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0202427964462886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1605527006229852, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0552394902557542, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.23358922381615121, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24785571575884346, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3851132491405744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.3474698490367207, enabled: true}
  - id: 2717
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6337836676739634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0968933284609728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0741650145795836, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5701670426291205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5630455175562408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49521309920404566, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38385148690004545, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.919312818212698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9599258691143974, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.45393282245176625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.338828281251367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1250193288332319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2718
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6268843073266224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0925284581482753, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8002626142953582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5381442996349386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6047833119498234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1712608297319242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8428808564616084, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.18641697828877557, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7070308873726192, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13290628909828428, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2908858331422341, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0367187738463324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0941586018175857, enabled: true}
  - id: 2719
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801153588857364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1193250640862673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27920740357377066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3479491124037026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9875095767419384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21026761455908005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5241310959662158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13656989468742076, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5037715270277296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0288020115085266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.504023375643821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39047310493395304, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16796642456974742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9102522774912738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.566053250585447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.791648323852573, enabled: true}
  - id: 2720
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0671743440730492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43756499418512207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8355414365057303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6258321111267909, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28253884559331666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1545410083108165, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10555493686945977, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4594625667389622, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.33044732092501516, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0202427964462886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.579158657164869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6826680801592571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.07811347271952679, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3851132491405744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.045199896247713, enabled: true}
  - id: 2721
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4531180210839332, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9539999164989403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1333476614500135, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5829980871312395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9037734744165988, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6760838031665388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6994633093764784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1555372403125856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4939017371141474, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.805146840372763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29765450070220156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26776000320258253, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2722
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6525623869222177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0645389538899894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9721562494068579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9613847899132149, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.08226744317498813, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09630444050181325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5521703103981721, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6647827296038482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7586027411117834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5940130738699273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7459706398121742, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5421428603452667, enabled: true}
  - id: 2723
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.36902855307743043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0968933284609728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5701670426291205, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8974439349630674, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5630455175562408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4763411044718043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8007947992596782, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6903919502240919, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21890308506309075, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2724
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9539999164989403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6134792823101458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6819528312804226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6047833119498234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07266841273813152, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5031358366148888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1555372403125856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5484054206219258, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4258830193613634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.691292226200994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2725
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4326487823424854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04711319658671048, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3845194993958834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6809483011739177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4605861053545195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4338970546257868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5356751754903877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31402988541550186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2658420632835812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7586027411117834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23732216130630712, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9620008375496968, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2319521864069913, enabled: true}
  - id: 2726
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6525623869222177, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2365372151703573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5433118511238546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1232991340892204, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.22334747760399343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.44229628681004085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.105574477439671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31402988541550186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2658420632835812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.32096508135785573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4105274439107943, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9916224046171807, enabled: true}
  - id: 2727
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.604473203402954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0645389538899894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6809483011739177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38187705621727897, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19692132773582535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18000671399294743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.593365803105668, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15282910920643786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2395181379937652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31402988541550186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.501095189001648, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2042376806695321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04860469481408791, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3240489118536223, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2858343106846157, enabled: true}
  - id: 2728
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.006259606970221987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9293504758527639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15838658542409761, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2778145259659568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3177441915646115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6128110114755574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5241310959662158, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1634054038120483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6745315832931311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8583841083494282, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.255375646009391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.107412888781686, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6121469276834102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.521153827904619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2729
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.604473203402954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6866380820861044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4739233706077485, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19692132773582535, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.056192868557784714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.425153105916878, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.948063888534176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9102904170168187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.013088049853559443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2730
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8801153588857364, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8253948725474727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4865002316606451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.045743244306756914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.163778697795385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6047833119498234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.05152399466776314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21026761455908005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7235986903137221, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3168203018604148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0460525562536844, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0880990862436768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8047172899049044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2318535112903661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.805146840372763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5230191856598772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5380546532355966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.566053250585447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9390879891791326, enabled: true}
  - id: 2731
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2013552638065932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9539999164989403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6134792823101458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.667534444002712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.620598166508538, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6047833119498234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6994633093764784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8707673432764507, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2323527759772213, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0101269283250445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2318535112903661, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.805146840372763, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5380546532355966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.30015489645439486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.282222067389105, enabled: true}
  - id: 2732
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7249929048972391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6843325817642754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0652387029856758, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0645389538899894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2920422460995912, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9500274797435166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8605761635940388, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12290957435398897, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2395181379937652, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31402988541550186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.504023375643821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2658420632835812, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.535574864973994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4288375682877242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.566053250585447, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.791648323852573, enabled: true}
  - id: 2733
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6284150129671249, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3048502068944814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4725049400830446, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9138795740523473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23139025415633613, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12587440321333687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18659399015549386, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2402536275033637, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0633375786314685, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02736192505588876, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7746997184228313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2734
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6668609055169513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0816948446541995, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.705518279500633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1110101459743904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.008976073674134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2164617809804805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5547288229018075, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5441107832962805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.14892471948161723, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1250193288332319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.1443731999248135, enabled: true}
  - id: 2735
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4168896765077106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.907297009561821, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.617230943279609, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3962665989993137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.641319231563033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9875095767419384, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24440943364401646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8572170616769472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6106722155796671, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.025648851003189276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.565801379043653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9102522774912738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22232600434870986, enabled: true}
  - id: 2736
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7886299421278407, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.38427853629857334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6134792823101458, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9904963354486941, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9669630616403907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5582329211251686, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1555372403125856, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16662174568951515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.032008044478226, enabled: true}
  - id: 2737
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9990049744988982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12408579292117383, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7897168880184215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0383359519969932, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.110291696488174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.13074625749874405, enabled: true}
  - id: 2738
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5998024996430313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.200617983740337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716551050493125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4199856407690603, enabled: true}
  - id: 2739
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.208660755852652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6770685251365555, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21369692989995728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2758456538101971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.11125039388813374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1975106796358369, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9971857862130757, enabled: true}
  - id: 2740
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.449499922334169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05882728799022788, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.992255202311899, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12283967283583672, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.596816628809173, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3157851329963737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2235527064409408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2741
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21666764862604493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.432983342237902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12450412885400106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6268490074976085, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2973805182035543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7104684273982825, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.656749031847295, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2044799350628107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6140871858991712, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2742
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0779097638013857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4022097486348128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2742568399072414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4220956610056218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.392889502388942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.270050846538609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.56423266863893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.895725750119575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0570242352049306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28551557411318035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1331433488785165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4015936665424087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.075837330282575, enabled: true}
  - id: 2743
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7058308956049255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3782219996478875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12791680798179733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4965798826249639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7022964871197148, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2527114048025012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9521882261731467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4083477897194485, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8236037310070243, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2744
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0779097638013857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4022097486348128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21666764862604493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6807579811021762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6958318460528443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8570431682211128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.844818116534145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4965181121585637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28551557411318035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9690109744716737, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1331433488785165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5437351867182181, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38273899516277665, enabled: true}
  - id: 2745
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9983691339638512, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3782219996478875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5277924704106725, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.184451642230998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6474637581526471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.59032052646975, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6478006476754132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5076380462866292, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3716862808194611, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6385610398149723, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2929075593681576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.441899030379169, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7148755374414617, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.273743999102178, enabled: true}
  - id: 2746
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0779097638013857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4022097486348128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.392889502388942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23737018615447047, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8570431682211128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5353947208248984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49271614229529326, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0570242352049306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28551557411318035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1331433488785165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4015936665424087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8128779518398112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.075837330282575, enabled: true}
  - id: 2747
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5966704791844046, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21666764862604493, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3782219996478875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12450412885400106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.184451642230998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1090665731551776, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6474637581526471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6243023590824541, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9521882261731467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46526979993639905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.019885931768299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.273743999102178, enabled: true}
  - id: 2748
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.12285844194346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.930423174280942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7620032125596121, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7083505560803713, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2346422597164147, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19993154050054662, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.040556614516355, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.529215587730221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2749
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5290152855017873, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0550518454147966, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16070907571041781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1204041976755827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4153500672608088, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5998024996430313, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34700402520103196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.200617983740337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12105201053561167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6395419857728597, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9150917236088296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4199856407690603, enabled: true}
  - id: 2750
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0779097638013857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4022097486348128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8227704528670325, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.693663360736773, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6474637581526471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8570431682211128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.895725750119575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12578863437107393, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9977504202092242, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12824504840166803, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4015936665424087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8071491267576096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.075837330282575, enabled: true}
  - id: 2751
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7058308956049255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3782219996478875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.67969918356711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.270050846538609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.30034833362988467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8570431682211128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.895725750119575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3716862808194611, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28551557411318035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1331433488785165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3085835905436014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10413940950451561, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.075837330282575, enabled: true}
  - id: 2752
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4503338887216923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4193902496337323, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4698613133850045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4045547691386886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.087534858320675, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6267888380498574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12770819331157468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3629181631843084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5178828555317854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9085160509539669, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7802949102972536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5716551050493125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4193100700712553, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4199856407690603, enabled: true}
  - id: 2753
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7058308956049255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.518072902068184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3782219996478875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26430836323410256, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.184451642230998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5512827502397954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6474637581526471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2045985678222983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9521882261731467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3716862808194611, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8741758387191241, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5563034562021715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.231395066381486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.271282034682166, enabled: true}
  - id: 2754
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1642558128851197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3053003179339355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2556181999363337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0022389274052629585, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.33149904732300683, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04577841646767594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8469517135566447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.7437357216968343, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.11709721115667451, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3845756907848505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1438867581260452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9751091290149607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5614580689153112, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.014983862503011813, enabled: true}
  - id: 2755
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14659071513880106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24220085233267952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.023125011115776486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5542232788814652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6474637581526471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2197457603720334, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.381744248910699, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0408964434983203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2745019278530102, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0177626291831618, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6842433985208105, enabled: true}
  - id: 2756
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0779097638013857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4022097486348128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.023125011115776486, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8606301337350004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6474637581526471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2527114048025012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9521882261731467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.895725750119575, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3716862808194611, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0570242352049306, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8917302123678428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2781229505907361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.231395066381486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6394927007249849, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.273743999102178, enabled: true}
  - id: 2757
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7058308956049255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9440821819316705, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3782219996478875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8915292824003241, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.184451642230998, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6474637581526471, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2527114048025012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9521882261731467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6932439744915186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3716862808194611, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.162223752930262, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16475785014932115, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3103201370682163, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.231395066381486, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6503496531043989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.22059513196546943, enabled: true}
  - id: 2758
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6342314527020517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1221399299338018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12450412885400106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.392889502388942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.270050846538609, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.100523623236507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.614837184366002, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12308192180329361, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4015936665424087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6961461902297761, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.075837330282575, enabled: true}
  - id: 2759
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0779097638013857, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4022097486348128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5255744748689799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.648945026277188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19142286766769784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.392889502388942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5894450717975208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.831047400553306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8570431682211128, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.548447704114845, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3027321698337511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2543030007653575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28551557411318035, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3614522206478266, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1331433488785165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4015936665424087, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23493998288869256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8772587045828236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.075837330282575, enabled: true}
  - id: 2760
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6641543120653397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8959563110515147, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.734347498338044, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5918530997275107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32354444038249686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.846645681004886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.333601582058807, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2427640730275031, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.20670724629595807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5024927060368083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.103550871500597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.921578484772193, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3692434377806242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3946659975983127, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
  - id: 2761
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2762
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9376146400512981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.033077268707758845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.196030916345315, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0401420698626094, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1503054969238621, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.339522956226536, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3286034001886974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.474022571063812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5462241993317276, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2763
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7022712390269892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6716555588206556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2641317517361985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.148757736161164, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43700872087371045, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2764
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.246551333180378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3601911564763263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38554591684477957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.7009530158872543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.29226833736851654, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.474022571063812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2765
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9836289374682059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08013684777454257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22547180728261274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9939960209029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43770686474393894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5966392685411471, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4140535391570297, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6012148714144606, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6030696183156659, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1475346132475417, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1014654410151157, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8472906692597155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.569202739322047, enabled: true}
  - id: 2766
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7786611238423217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22547180728261274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.552996242325918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03771732444202924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.779310549537299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16835632273565693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6555894246900564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39411952725744387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.474022571063812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.796529155123814, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5334581768472149, enabled: true}
  - id: 2767
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8610011748167667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4665975409360272, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3646494758070156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30983883603467866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28932779318648866, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8158358444733554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6716653200221399, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5149051946942532, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2768
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2750254906416085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8836630906638305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9423474819813699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9086541221783813, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24014953224427066, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2769
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20424837140050153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.30255370570595447, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22547180728261274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9617344604486838, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.127754509760074, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40371615423146634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9915420992818746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43770686474393894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8204248961131894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39411952725744387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.474022571063812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8472906692597155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2770
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20330721816315128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46637169823276436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2100738078240085, enabled: true}
  - id: 2771
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2004138995688196, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1480746274933935, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43770686474393894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.16272317794968616, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0990533499332886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9885817620389108, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2772
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20424837140050153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3716703689733407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.471117112302934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43770686474393894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.615857570115153, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39225603828000555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.474022571063812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6338777237035816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7371248126949308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8472906692597155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2773
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20424837140050153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22547180728261274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5822060679543122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06837347926993509, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.0063325796794116, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39411952725744387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0306276528288856, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8181386043457871, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2774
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
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46355398778576307, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28255758459067504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0783851390954218, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5798029955901665, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2775
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7462866275454033, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08195348673537779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5044315343728174, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5458568173567551, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9292998423497891, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3177978330451205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.020283626200189142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.426405984813176, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39411952725744387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8504988288773921, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.392456661787144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8472906692597155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2776
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20424837140050153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9165353952205385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.32244846354452406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5460715970824617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.325982101130101, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.505283898102311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8139549845319425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6062417161041153, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2777
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20424837140050153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22547180728261274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6158755248849395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2996068314236522, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3227640455296847, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04215283709501855, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9366387008754478, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1678100430710843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6818511742629902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.747744534144147, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2778
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0527775246839928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8375579662551014, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22547180728261274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5338597999457235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2109908553322133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43770686474393894, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39411952725744387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.48038618122868737, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.474022571063812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0506927741432748, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9596666151291675, enabled: true}
  - id: 2779
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8236987308914648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20424837140050153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22547180728261274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8280639005869188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2699599147064604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9615539691817745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.934113705676662, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3036029527592565, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1628880682574516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4178722472969003, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6121511914194229, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8472906692597155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2780
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0844395807948481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9118466186607423, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39411952725744387, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.474022571063812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3622480042565839, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8472906692597155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2781
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.089184535752347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0803367722400146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4989907114290505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18060126391514442, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6596221081921781, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7798576583349404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6177849220843001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7046227270693315, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9529924256445136, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.02143136067144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 2782
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010606624104455564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.333312111562397, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2979896171553986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1840931544269095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6069517988943909, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2783
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0918950755900734, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2524076656891634, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6909900328051408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2784
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9841453496327548, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1335610826305222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08844411593838564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.05624609574245834, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2785
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0505723570305805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.459648603214532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.004186094733321599, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3343016364012982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7111313215434355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4931242151977959, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7671745829571773, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2786
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.452479878799224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8678537954278367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3386006998971571, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2629554388076265, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.40399279339537975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7409616031088784, enabled: true}
  - id: 2787
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7354107765060502, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1401819147421802, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.474022571063812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.120895143557584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.2815740723713014, enabled: true}
  - id: 2788
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.642995535648221, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2387174329642756, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1624233487232234, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1572659003666278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1310088690348237, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02625801597691113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5122857740057312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0701453130683147, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8936740379013777, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.10422897265372688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6533825322569824, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2789
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.20424837140050153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8688743390409561, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.655448407216746, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.520683454789497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0063125678055787095, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7595054835144366, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1622616849882703, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5114145121022972, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8472906692597155, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1903720096939645, enabled: true}
  - id: 2790
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3526941679421647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6752330757075133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18722128901291724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03459938294413255, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7161266331226213, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3049672181794429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7632672479818986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5578721560014555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4853625436383565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0838987537844567, enabled: true}
  - id: 2791
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.3685343732083703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0375380139376316, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33035660576467596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6716112325471912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8831180207706699, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16823372428301855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18670224987257478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48254983041600086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3774404384800082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46852252958440443, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.0175527755000304, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.894666515715181, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3918429530716784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8287573372614581, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6693031030056347, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3259711260327077, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9589129578949454, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9874262894960957, enabled: true}
  - id: 2792
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5113122284524834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4832692524214724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8166871707103445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1379755042189754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8372817834743893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0820669573176187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8139010351614189, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.142664523874108, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5459100673056647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4468404069146623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2401785814300339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8194926774837681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
  - id: 2793
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.199079417720376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4832692524214724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8166871707103445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7346599038518595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099334566665543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8846607028046696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7734295330747694, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.004308643479557, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5459100673056647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2471692913243493, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1830865742388279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8194926774837681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
  - id: 2794
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5113122284524834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4832692524214724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5009489787408263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4191767692715804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4358985848666237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0529268783265533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12927765750895037, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.142664523874108, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9393757159447336, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9443034912566008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1830865742388279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8194926774837681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
  - id: 2795
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5293036039091035, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5931624392167674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4832692524214724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8166871707103445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1379755042189754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099334566665543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0529268783265533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2986913720854962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5698362285789835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4468404069146623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1830865742388279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8194926774837681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
  - id: 2796
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5113122284524834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4832692524214724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1542986287161723, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1379755042189754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099334566665543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4801354620479656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0529268783265533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9570806152498649, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.142664523874108, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13368455592843073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5459100673056647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7182161302438699, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4468404069146623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1830865742388279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9429867470933422, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
  - id: 2797
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5113122284524834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2662495261994359, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8166871707103445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1593091371617534, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099334566665543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0529268783265533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8039291249493314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5459100673056647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1099308406394135, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4468404069146623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1830865742388279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8194926774837681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8536148370636841, enabled: true}
  - id: 2798
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4073921217828915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4832692524214724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2168497601505196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1379755042189754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.099334566665543, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0529268783265533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.142664523874108, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5459100673056647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4468404069146623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1830865742388279, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0958607422633304, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3198755787681233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
  - id: 2799
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7653201841594837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0355436298721357, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4832692524214724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8166871707103445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1379755042189754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.392952481071977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0529268783265533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.142664523874108, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6342360389909255, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5459100673056647, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6973509580640578, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4468404069146623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5500856221533248, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9603869126610123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 8
    created: 0
    members: [2700, 2701, 2702, 2703, 2704, 2705, 2707, 2708, 2709, 2712, 2714, 2715, 2716, 2717, 2718, 2719, 2720, 2721, 2722, 2723, 2724, 2725, 2726, 2727, 2729, 2730, 2732, 2733, 2734, 2735, 2736, 2737, 2761, 2762, 2763, 2764, 2767, 2768, 2771, 2774, 2776, 2780, 2781, 2782, 2783, 2784, 2785, 2786, 2787, 2790, 2791]
    representative:
      id: 2672
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.42204499890470437, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.08355357874909064, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5439942932829813, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7436437760139015, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 25
    best_fitness: 10
    last_improved: 17
    created: 13
    members: [2738, 2739, 2741, 2742, 2743, 2744, 2745, 2746, 2747, 2749, 2751, 2755, 2756, 2757, 2759]
    representative:
      id: 2633
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1469954485254719, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.492942581824287, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5563154470237237, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.594448337362212, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.023125011115776486, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.44739222542256996, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.06252014954584761, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.11973093341388807, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.41933451707711766, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9763048884165957, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.0681705864647237, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9699235246113876, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0570242352049306, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.1152433508007158, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5676418560247742, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.13579457772774736, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5906441325689964, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.036455488659505986, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.18601100818784377, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0421405550799079, enabled: true}
  - id: 45
    best_fitness: 10
    last_improved: 25
    created: 25
    members: [2710, 2728, 2731, 2765, 2766, 2769, 2770, 2772, 2773, 2775, 2777, 2778, 2779, 2789]
    representative:
      id: 2685
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.20424837140050153, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.22547180728261274, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1978128240218422, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6506664088700818, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.43770686474393894, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.1752665580391937, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.39411952725744387, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.474022571063812, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8082817832793232, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8472906692597155, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
  - id: 46
    best_fitness: 0.28803219253467927
    last_improved: 26
    created: 25
    members: [2788, 2792, 2793, 2794, 2795, 2796, 2797, 2798, 2799]
    representative:
      id: 2620
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5113122284524834, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4832692524214724, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8166871707103445, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.1379755042189754, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.4674929346393712, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.099334566665543, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4178085947249142, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0529268783265533, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6852231449881028, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8238408996316824, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.142664523874108, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5459100673056647, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9655150721845911, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4468404069146623, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.1830865742388279, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8194926774837681, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.1165346240429896, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.020737460368703, enabled: true}
  - id: 48
    best_fitness: 0
    last_improved: 26
    created: 26
    members: [2711]
    representative:
      id: 2674
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4531180210839332, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.05624551278293893, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6134792823101458, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.660499006394668, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.620598166508538, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6047833119498234, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.011743318061968155, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.8834880138884933, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.6994633093764784, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8890641820547216, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.08755274422189441, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4507832883021763, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.13238142502051287, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7287029772996698, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.8042166895252818, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.805146840372763, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1255927846110914, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.100219987232437, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8472906692597155, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.2887695650047117, enabled: true}
  - id: 49
    best_fitness: 0
    last_improved: 27
    created: 27
    members: [2706]
    representative:
      id: 2706
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6429779972398046, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.43756499418512207, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.3665979751559694, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.123553311981757, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4933381409955344, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8159318130978512, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.28253884559331666, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9922158539263028, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.9789222086868195, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5806516205252715, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.4594625667389622, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.33044732092501516, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0202427964462886, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2658420632835812, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.1487609159860009, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.36320241941620546, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.07811347271952679, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3851132491405744, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.3474698490367207, enabled: true}
  - id: 50
    best_fitness: 0
    last_improved: 27
    created: 27
    members: [2713]
    representative:
      id: 2713
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3619123622040146, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6429779972398046, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.43756499418512207, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.3665979751559694, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.7469169257426254, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.1600449780216144, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6961764294487168, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.44229628681004085, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.5748621752085015, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.105574477439671, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.09243773828852803, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.7807104415884383, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.3951613587791404, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.485598068803498, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9877110059279544, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7772842197311526, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5125145065010248, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5577385050871866, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.3851132491405744, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.07399442114926069, enabled: true}
  - id: 51
    best_fitness: 0
    last_improved: 27
    created: 27
    members: [2740, 2748, 2750, 2752, 2753, 2754, 2758, 2760]
    representative:
      id: 2740
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9769895227618903, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.949338777863173, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.1866947926836766, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.449499922334169, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.05882728799022788, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.8595217185814357, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.253334826580645, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.18605699562532574, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.120054472453698, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.731026231847964, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.992255202311899, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.12283967283583672, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.596816628809173, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5241224405761851, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.224270115888566, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.3157851329963737, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.4301358530967572, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5013791822049306, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.2235527064409408, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4848770278000884, enabled: true}
champion:
  fitness: 10
  generation: 8
  genome:
    id: 837
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5915220835814651, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2346910789759828, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17525760036826288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.161035052141868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.508859077787926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.644677581926012, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14858398028267383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17243844096440164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5411116146799508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0638454340051153, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39039644854791683, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9471379845146475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.019026889581420736, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0962703402199556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.813968991647757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03856677123048713, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7006841090169831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09027810063470737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.081017636341317, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9224703496380444, enabled: true}
history:
  - [0, 1.7158645371489387, 0.019725492163839994, 0.17180918489269978, 0, 6, 4, 6, 20, 0]
  - [1, 1.7158645371489387, 0.020831635772363064, 0.1736889281513751, 0, 100, 7, 6, 20, 0]
  - [2, 4.787760034547451, 0.11260343905923265, 0.5896078463066625, 0, 204, 6, 6, 20, 0]
  - [3, 6.260495647215496, 0.23253549554110994, 0.8712287945668437, 0, 308, 2, 6, 20, 0]
  - [4, 6.260495647215496, 0.20784410659487032, 0.8447136320309129, 0, 400, 3, 6, 20, 0]
  - [5, 6.260495647215496, 0.24481795802065456, 0.9191629497429594, 0, 500, 5, 6, 20, 0]
  - [6, 6.260495647215496, 0.18775368440674053, 0.8109368710525598, 0, 600, 7, 6, 20, 0]
  - [7, 6.260495647215496, 0.41832612972777705, 1.1783799278692573, 0, 700, 6, 6, 20, 0]
  - [8, 10, 0.8656711288227548, 2.0648008935077358, 0, 837, 5, 6, 20.01, 0.01]
  - [9, 10, 0.7807744993993804, 1.9539777675744812, 0, 900, 3, 6, 20.09, 0.07]
  - [10, 10, 0.7501750434228547, 2.0126935869686986, 0, 1049, 5, 6, 20, 0]
  - [11, 10, 1.4084213416009612, 2.8663433403955514, 0, 1126, 6, 6, 20, 0]
  - [12, 10, 0.8215821680424078, 2.147212292289097, 0, 1200, 6, 6, 20, 0]
  - [13, 10, 1.0814966515430648, 2.7134393583925647, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 1.0172267031085156, 2.0502509563559745, 0, 1400, 3, 6, 20, 0]
  - [15, 10, 1.029904991325862, 2.1842083098776053, 0, 1500, 3, 6, 20, 0]
  - [16, 10, 0.9647863631836845, 2.062556406649722, 0, 1600, 4, 6, 20, 0]
  - [17, 10, 0.9497153109525729, 2.0098861681611218, 0, 1700, 8, 6, 20, 0]
  - [18, 10, 1.0340095941045755, 2.1563479427705357, 0, 1825, 9, 6, 20, 0]
  - [19, 10, 1.7043509628156819, 3.1643467102705, 0, 1930, 9, 6, 20, 0]
  - [20, 10, 1.0746756766817935, 2.646339225047517, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 1.1016615090548085, 2.5272860709676377, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 1.5469622300581969, 2.9963755423795675, 0, 2200, 4, 6, 20.01, 0.01]
  - [23, 10, 1.5101026192166775, 2.9633831820335628, 0, 2300, 2, 6, 20, 0]
  - [24, 10, 1.054187856516902, 2.268272549266102, 0, 2400, 3, 6, 20, 0]
  - [25, 10, 1.0607420708897137, 2.4898586898915362, 0, 2500, 5, 6, 20, 0]
  - [26, 10, 1.1952815719468228, 2.640538019489402, 0, 2600, 5, 6, 20, 0]
# checksum fnv1a64 b110aa5fd57e6a9e
