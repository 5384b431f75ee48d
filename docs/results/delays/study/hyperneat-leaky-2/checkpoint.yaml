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

rng: 10236028141994027246 1610272219215294626 10817930669901019772 988222077552300254 491827919845710200 1592195877396856408 17001771781214922121 4854116175143785341 4898819603845785657 11956853723423342894 14990175263199354024 6785547885708509235 10476101702378080480 12666578315563822743 7620226028976066731 11198528116988193227 4630977194880219399 2477325623382483265 18182441222283720089 17434218445884024520 4306496983787181089 11298636754476547968 3359623289979024585 13126172715831777974 15563898344595291025 17365723801691171255 15174834847392368107 10342951718553947299 17674161008034728172 16677178692522419938 9609240888786560669 11734824899146115576 11102934628707434154 13653786852611344940 1847241353931581750 4601757403539181415 12576044140279847362 10414863785154832161 15311135724586684951 17757657063773120173 18166094895635604828 16026398889645528726 2737094926863883738 4871091302080648080 6448431908590554975 7201548847266405933 8480824125342807004 4795669968695839053 17686443728591735798 1156505066120675707 11741972743397401480 8069555618975645198 10526279987131546224 562397665129136349 14074887407380802047 6076084102314148467 8131971167392960292 8614145412742216647 5258664339609770020 7856825186558651527 3724027211664383862 2281833111812061447 12627404652842737566 5115760407339317827 13861144202898384475 7697393103171833751 8525641075402932582 1402714757208094920 15990351299275544621 15326871420822053990 11763343777048165384 9557768502978041311 16784564768871523567 1002302292426624908 12875732458108796382 17222676974378564612 18355280332290611180 2794328915379263374 15935189781902009142 647008449552059206 10621896592391005082 16289728557328060232 1221641201894538086 11428170326853951530 4890895485940066066 3867335471775615035 8375314044790424304 13304959726095996843 14310483757667417330 1714713072685241579 9744669753225179904 4614773156567797803 16569192135433801685 1759244932387671110 11429652866042560264 5621717785447587739 10569774129577685928 12501489446681294659 9640698831718470530 9857411821079569135 14055804351912402297 7157612815054400479 12104087541432867244 9883866390213471002 13221287344153471403 17932490895892884947 16801563090054242196 12775134839962654417 18241458285967719019 16033903452711263804 2680338129922181214 7805687994469507120 16714769109363427764 12234177729461917509 3661866897677010474 3022100623508110019 15763710959985940534 17496076862152154103 12916720962374915739 8692457963008501929 773278517503572959 226318329069078278 11780412139529625673 15861993872672669464 14993070098042629418 9167080086640881794 7902755522880052237 8681281814742474084 3010421635042510710 3628437099555911102 30693658888593338 18080291121237679738 6118616694739163708 12784018338479101666 6773866560469603207 9360400100618708970 9949092258097958830 4497188165607869247 4837289521263960731 16419767593061025617 2669989233810929170 1479543578482169862 16181004229022264243 2048575646610275904 13548419454802682291 2018446251933203774 2990601282032455889 1807591258324102269 11877385048030282808 12715841440965144242 12454421474122611316 442175667791237173 18378587285502844444 116995787612999987 16864851384625072373 11252625183117004384 13101650344583246017 4548725362214961624 8428737053116832549 672627631970368271 1056730693620212199 1974890539109061148 15466321787636683043 811952934297955452 9726342605556820861 14406960203873551625 4032776914060142044 16279427351991652416 7449543341973213695 14952471461473835258 13278073274475947201 9871070042059199798 17516768192930592058 12824880112732725027 16542158081874166611 10996664495231295323 5876481329357894646 1803188001538455852 5976274377569335407 15267680105581988268 18099236187347337544 3575563709961350600 2327457297451363813 9428053741061251770 14857105320584566082 16436173943520314302 850928261486891602 17954153150163937160 19763271730538575 16070595579615012090 5841314353372191847 3359694259633553150 9879801717767786624 7076097399507744057 9481434330773999239 3579306705779518546 4957382081531035469 447607520942153763 4885790660925826452 14175378622235785433 12644570688678203244 1722953915305642226 5266521393125281890 18358015905592128077 10682834893258318126 14406214616505371204 13138067301305569937 3674961327167689894 3338177790405433439 15367398610064375539 4187597859972488093 963318080398314783 14007211470525068795 15508576939857821062 938421928776444138 11251854983053741211 10019371163822600487 17026222434537850498 17560074842949831592 2113500842814544599 12706292806768268884 9566357547497108111 12856411337237801554 2009656684540128036 12382411247840239559 1341492090872425120 14266817459034807564 17922714316687669150 4729565700798785049 2564494307219140284 16264986056729661973 5738734062813304059 1927469955345009761 13007638544493706330 5485003667557876013 16071228532591995771 3602756299870617130 16584889544143033818 8575940760091443056 10947421063343629380 1743768658517076329 16875451568897428594 687190023414519081 11446616036846231281 17574837837477789567 5768447741738565213 9088578148040939811 7158720857450313807 2525788539067440466 10411566396184680472 7812450971597229232 6296274497649769004 13098822495228622323 17154844423557647795 9210593587915265947 13920330063891976696 3648249272169182120 4875621827441686720 11099181661618171662 16615647218378958104 7169755165414227403 1506567694688207859 6662891400822591881 5707747342107440275 10330975199706758726 7820398616653202582 14655362435617452914 13813552518261786721 1411553007306083787 6785725134238332082 1800025832981241118 7927243849601286828 6480409184678542695 8906816388347625826 12901016393173995928 11435857534690738610 13455142804775939524 13936028597672818415 18404797161578700832 10420782167914491992 1327053218775620382 15978347288749273662 14952103589967995416 7540019775286274977 16360564757687676871 13341754769076222022 4002094876150027703 3045536463941943201 8918935670791517060 6350519695796345820 7364018623216517036 14072111422795441444 17584979047950890960 2588016786966296382 11414341302294168974 3583798427441780366 8824924518183566081 4946269496902991867 17956032279130206101 4924787577382714182 1709918055966139051 2000795077776886208 6038547212954533063 2931760493912456158 9353970987782148559 6647057720127506976 3403574352458196064 3538097286567666917 10455825081181008951 10177145389180108128 14822177561416261415 13950326013095811607 3
next_genome_id: 10100
next_species_id: 15
threshold: 6
innovations:
  next_node: 9
  next_innovation: 14
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [2, 7, 10], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [7, 5, 11], [8, 6, 13]]
  splits: [[0, 6, 8], [2, 5, 7]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.049779855089801706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4458740085414075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9536939326610779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2720245739098455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.687657675970219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1410651085315173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12022887376127353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.050953301640646265, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07857471655211422, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6573932193873016, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8729041221756217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2474753355559631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0073522647587019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4168757889109857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12022887376127353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2935512992128533, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.109855503037061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3463347048864589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3966887439358278, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7540024401148413, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5224594416454369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.448163028939753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13079706763820434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8720979346983423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7926635520698948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8173646551889967, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.605181959100848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1545231434967143, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7639830311777986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4093807154066216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3892049653397789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1823199405853355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4491562906479794, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4182528109270656, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1779395482719395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.713328562519099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6716627845714274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9031490997486318, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7233954671918941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.928548351541893, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0481064547940186, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7226240510074569, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9592258587472682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1491785917422357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16270237371630225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04250751125874658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0004643093600145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.853602058913368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1747975145948866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32440950393554546, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8729041221756217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4042647500190023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9888142002984386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3844009890874861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.013227929521324566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5725859082450304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11318626497046602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.425430170475305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16025158065041484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5752324409232179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43206926684434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5912908175936298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8056685125293808, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.721969839470125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04250545336175193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22322384903105913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7236844143986738, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8607751986444256, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4349721818196924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6175249803987238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8019930840916227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11674955372037694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.721969839470125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27488771484562924, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9158572097876745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1378483160429338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7236844143986738, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7639830311777986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9516109183746314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7471192901034662, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7460376509271511, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8042704359407749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2720245739098455, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1491785917422357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8002899959372891, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04250751125874658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3734806882371806, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2127993882652057, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8053984824943936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5929100341480613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7564660303071118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2180960912341905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6191203455440666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2812001156649886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.633133966930706, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0746778198795417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47788793844220856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9916658393493949, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1390782937247737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8673126830961371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.601532413317658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.498830778715575, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6242590753686649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1453466862479943, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8013180218910416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2578755824545724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28489326898659173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16433375588135482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49280488052770455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.395465271738133, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6542712822642364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7874666714963663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.029116728063530925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.783073589085969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09830213955398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9070688941346714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.295468865812732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17938253220806183, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9962890795948958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1378483160429338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.593526068791211, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0426736268219332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7451580988091456, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7761626394042882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2633859634371114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8551624273663225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7761626394042882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.601532413317658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4063772421927838, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8551624273663225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7761626394042882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.605181959100848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9142181890513266, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1396212151702665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.27404046769858, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.982897376684371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8617773734670755, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8729041221756217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1856269791823726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0329182505338954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7149544211649288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8565241059280355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.951225615185476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982904724005265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.498241151741964, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1445313427499255, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6926691434865323, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7761626394042882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18265739243111476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7422647156897926, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49280488052770455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.8123524267336677, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6149667126662295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.500517973686657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3717614255636577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3300300471916193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8720979346983423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.853602058913368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.2148224398687364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.397749976910006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.029333487366791, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0803950827797086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.260826923787518, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.2140456224043303, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13079706763820434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5916056640044504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6846845383177066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5110856502811518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5501988403560293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9504724727497661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.114587343508452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7564660303071118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27065410014806024, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.156397356591242, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8729041221756217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2474753355559631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0073522647587019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12022887376127353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9888142002984386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3844009890874861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982904724005265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3650599092822704, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8739974835836872, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1919150814548851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4240012250947869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3091230605988973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7149544211649288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27699714951450904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.853602058913368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16025158065041484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9894993655182347, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1884886644732813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2860410208345867, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.510648766016569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8551624273663225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16132969881391024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8417835021548894, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8962341113063803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3892049653397789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.307207144956889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8113965851907352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.03269090817864817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9121088970677993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28183158538345143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.071117293218975, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5725859082450304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9592258587472682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1491785917422357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8107886350372532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39821855184657357, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0004643093600145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.853602058913368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21493774017060008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7795510780803009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8857983533013096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.721969839470125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9962890795948958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5578129372394538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.07739156717108875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.049779855089801706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4458740085414075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8977167569040971, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8042704359407749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7233954671918941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04250751125874658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.17934958323834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41375371502122943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8496947296484776, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4392021177512462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5697524073637208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3507910981599979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5804285137630589, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7915830570557976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5592203205349398, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12548035682222064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6219343693227334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8551624273663225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7761626394042882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8962341113063803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1461707083585795, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3911839357802718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16025158065041484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8113965851907352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7460376509271511, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09829394225263544, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.9053929946369568, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6669229106445462, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9633515291315838, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.385406353255496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.672880747248222, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2633859634371114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32469301706527065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1174902478554036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.307207144956889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1390782937247737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8673126830961371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0128818710364453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8316398544936705, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.5307213821860506, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.681458525041386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8857983533013096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.058791185797463674, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9287132736287548, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.670365298890756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08844626614307341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6102119529662269, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1360340224917893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5906215555504085, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8496947296484776, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8328247908956201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05532940215200066, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6900850259549136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9674695317930342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.270256070220367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4698047886317935, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8525474486944797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.307207144956889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.29334536131248146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0237726444961566, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9670506420699008, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5789748457033226, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5725859082450304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09598065684956958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5697524073637208, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.307207144956889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06963105437027117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8673126830961371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43206926684434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7148192954542965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.071117293218975, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21568699681178394, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1297131089832886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.29199159631055216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4093807154066216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7551142903580392, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9504724727497661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24974131074041178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6554345558729543, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8019930840916227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2513274174814861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3892049653397789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6736862616758545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8113965851907352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5821151509757811, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28183158538345143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5725859082450304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1092058970949964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.460564271177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5274622981394266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.046948367165084104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43206926684434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.433606803370432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11012037768074483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4150145440053552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4458740085414075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4732982298927413, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8326615210758752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4458740085414075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9504724727497661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24974131074041178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39408400196660026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4674694134775431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11674955372037694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3995932311463468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.418996529039036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.156397356591242, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8729041221756217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06808292195843135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0073522647587019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3224365936956831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12658630715986197, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.431025635981808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3844009890874861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982904724005265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8610600779782034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02380767337438927, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7558972840080759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7152181255130541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7353786476847908, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8013180218910416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4512124599202809, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2703383635361787, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9164819838100313, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5606805189475214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0711148168822056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.385406353255496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5506426780396096, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5725859082450304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7691722640433993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2978167940693963, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8113965851907352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43206926684434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28183158538345143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9150115746631637, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6809491441641446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8786392449599152, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8113965851907352, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5735221399091563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28183158538345143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0768623445494336, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5599138519943145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8013180218910416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03773857298455231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1245855167686506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1884886644732813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07620562473684717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8729041221756217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2474753355559631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0073522647587019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12022887376127353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9888142002984386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6963133716041976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982904724005265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3463347048864589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.202527414705268, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.922849500610484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.500517973686657, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.878805373472337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41469591313038257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.506112903776238, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8328073186042815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7460376509271511, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28183158538345143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8729041221756217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7031513719636084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2431126898981129, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.29405183630408344, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9888142002984386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7343666097564074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1116287870782737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34758137287610597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6573932193873016, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0386777467019943, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.025654086499346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7564660303071118, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8720979346983423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.08844626614307341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2474753355559631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8247851909843819, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12022887376127353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5236104412477829, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3463347048864589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4842324939438214, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.049779855089801706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8969517842240395, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2341468396299189, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.27296174397936723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5018296555681998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2312338170183135, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.548074553890048, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7216442657030085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1823199405853355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12022887376127353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9888142002984386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5494699952089319, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982904724005265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.508840982356956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.633133966930706, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8042704359407749, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9592258587472682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1491785917422357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927326571854385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04250751125874658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0004643093600145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.853602058913368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1747975145948866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41375371502122943, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.075887002677357, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1482971974286906, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9592258587472682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1491785917422357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9927326571854385, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2564790858994048, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6758617360830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2534710020755253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1884886644732813, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6347371060096012, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6242590753686649, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.681458525041386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0336262753822392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.14461133081775582, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0830148891476938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16433375588135482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.574264869407513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 4.217902452083438, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.24130826759374674, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2677160318401268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.818065422348733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12022887376127353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1268243433066458, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16433375588135482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3463347048864589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.735833715425644, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09830213955398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0094720904622063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5224594416454369, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13079706763820434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9270923648638472, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49348705823606265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9962890795948958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8124531415106293, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6453816280596105, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4714915234747542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8614610291227025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0522513701612326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9331057821667768, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49280488052770455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.182510031822989, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5669243850921308, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7877397044640062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.721969839470125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2997730141298462, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2643236082885958, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7236844143986738, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7291741722973872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.1491785917422357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7642066579063516, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04250751125874658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6253649000367948, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.853602058913368, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6892145344876837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7639830311777986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5943084846065707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4917595336414018, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.995296008750953, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7653009963506454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7639830311777986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5518809215192424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5951687079851924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8032355480599681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982904724005265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3463347048864589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.563496282333643, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9504724727497661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.202016757066891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8019930840916227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11674955372037694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3995932311463468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16433375588135482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.418996529039036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4403498890721607, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.5857993815509914, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.575782160014838, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24974131074041178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8590270147973463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3370283039611416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06326446744902414, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3995932311463468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.418996529039036, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.156397356591242, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2474753355559631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.049779855089801706, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12022887376127353, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9888142002984386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3844009890874861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.982904724005265, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3463347048864589, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6573932193873016, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.748396813322934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.681458525041386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4958985955225881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11674955372037694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0008855310446196, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16433375588135482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4146294287945844, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.49280488052770455, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.395465271738133, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8170798955772085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5727358740406499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4458740085414075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7064307554951519, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8175940040061367, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0548738926584416, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11067435639606596, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5573892523078794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.721969839470125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7460376509271511, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.5361503675533417, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25986088108203653, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7236844143986738, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7639830311777986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.515545233621011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4093807154066216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1600924213351964, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9267905615135378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6813822900203086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.55859356213432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7355489691379153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8720979346983423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.605181959100848, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9504724727497661, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9592258587472682, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7711142333424923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0727281439009824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11674955372037694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0004643093600145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35448129248541527, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6147009411174544, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2052542781253113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9341039530169519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.03681341364364188, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.00508496135107786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7761626394042882, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8962341113063803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1681720210031168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3308040121389532, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6994475593381155, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3892049653397789, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299124498233926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5123617158697182, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.381290437281303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14571443794437366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4847007283429412, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28183158538345143, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9137294411393921, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2633859634371114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09598065684956958, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3627711667998752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6390435900283093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13984481215671696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.601532413317658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7148192954542965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.071117293218975, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2633859634371114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7365883822597111, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0721694640204193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.307207144956889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1390782937247737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8673126830961371, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.601532413317658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7148192954542965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.539235882186047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4790101921222476, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6775870183463466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.32549550725918264, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7711142333424923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8857983533013096, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11674955372037694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3995932311463468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2140220441227209, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1715195010273964, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09830213955398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10983217729278272, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5573892523078794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8187194664805104, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.721969839470125, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9962890795948958, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1378483160429338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8653420601879545, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0977290785818483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.681458525041386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6419603587353155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9792521381118953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5685356102055237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26415697557271023, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.788438138427763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.535605672241315, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4769330521085329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7233954671918941, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.4059823844085733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5341970063830322, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9095988272593494, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.669795023942564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5122499188870187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.161536300065711, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09830213955398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8425201548966128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5573892523078794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.059966827494237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.046948367165084104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.43206926684434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7626679928161806, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1378483160429338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4777831539216228, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.09830213955398, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3521895968103684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.681458525041386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08399292049785619, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.313118791392057, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8750552552016697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3093725396658269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4590321048669486, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.46264801938904065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.589276287098484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8551624273663225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.03878437764389637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1869816717319648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8663982734289747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6990648816171117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3006148133409736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7115634387105274, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 18
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9928
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1280294728384872, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6148857290569921, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3968399960314155, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.4280404730386034, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2131735852940786, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6514528299336692, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3510935969423086, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.906857546085213, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1677045765895662, enabled: true}
champion:
  fitness: 10
  generation: 18
  genome:
    id: 1879
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9826033782365511, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05705772161228395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2820656603601203, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.1136462128130615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.0845300706297053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3462336647621744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6976063032714553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7260799905230972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1983267460188232, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.3533838319853926, enabled: true}
history:
  - [0, 3.4685033308253295, 0.03560931291247764, 0.34507506989546105, 0, 44, 1, 6, 10, 0]
  - [1, 3.4685033308253295, 0.061563874383435344, 0.3837935269655556, 0, 100, 1, 6, 10, 0]
  - [2, 3.4685033308253295, 0.05298407623145038, 0.3681892861876139, 0, 200, 1, 6, 10, 0]
  - [3, 3.4685033308253295, 0.03469662910374097, 0.3451105692371392, 0, 300, 1, 6, 10, 0]
  - [4, 5.375054784696004, 0.09339675170360348, 0.6338994038760402, 0, 486, 1, 6, 10, 0]
  - [5, 9.98928949435278, 0.17489312193449133, 1.1401840846448286, 0, 581, 1, 6, 10, 0]
  - [6, 9.98928949435278, 0.12117192755454159, 0.9973389035146819, 0, 600, 1, 6, 10, 0]
  - [7, 9.98928949435278, 0.12154376223956014, 0.9991522020865097, 0, 700, 1, 6, 10, 0]
  - [8, 9.98928949435278, 0.15276984590561904, 1.0517962277640696, 0, 800, 1, 6, 10, 0]
  - [9, 9.98928949435278, 0.2615139343015186, 1.3129303601330122, 0, 900, 1, 6, 10, 0]
  - [10, 9.98928949435278, 0.27997646206934396, 1.2609513015188047, 0, 1000, 1, 6, 10, 0]
  - [11, 9.98928949435278, 0.2063275312434808, 1.0834278782996012, 0, 1100, 1, 6, 10, 0]
  - [12, 9.98928949435278, 0.34257599136866274, 1.4020984259463496, 0, 1200, 1, 6, 10, 0]
  - [13, 9.98928949435278, 0.3899596054012537, 1.5864879822648796, 0, 1300, 1, 6, 10, 0]
  - [14, 9.98928949435278, 0.19670609354550767, 1.0814883370404953, 0, 1400, 1, 6, 10, 0]
  - [15, 9.98928949435278, 0.4205271268341808, 1.6480088596949491, 0, 1500, 1, 6, 10, 0]
  - [16, 9.98928949435278, 0.4352377270937095, 1.5266385775441047, 0, 1600, 1, 6, 10, 0]
  - [17, 9.98928949435278, 0.48658244877072343, 1.596280227878021, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.42662096973504116, 1.7006068176414584, 0, 1879, 1, 6, 10, 0]
  - [19, 10, 0.33512433012109105, 1.3409188924963649, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.5795470564971377, 1.5084778333915083, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.47033629464604876, 1.7917221339781109, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.5861314309815835, 1.6894682074501388, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 10, 0.7104771492780482, 1.8974245893369424, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.6237778589369499, 1.6611094253636285, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 0.8714310439228289, 2.186127922310923, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.8871946624123253, 2.0507024920542167, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.6361767826495502, 1.5991908908590997, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 0.7132261698985175, 1.8958602628167822, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.7760738894386666, 2.0309238611842613, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 0.4270169242887637, 1.3870261846252996, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.7735704446864712, 2.0489232419957095, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.9252399375729428, 2.2256730900932507, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.6509430702266802, 1.971672945441443, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.8572481075768372, 2.2136945994326798, 0, 3400, 1, 6, 10, 0]
  - [35, 10, 0.9035363047502329, 2.096251607416382, 0, 3500, 1, 6, 10, 0]
  - [36, 10, 1.440076921552076, 2.5066927693913184, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 1.124171931860581, 2.687938376804147, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 0.809406291368703, 1.8890322026150668, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.9014597346597334, 2.073914175986073, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.003557448162109, 2.3561552291313483, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.1614957211103658, 2.4508203055462454, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 0.6448537724468373, 1.676230816805564, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 1.1727560972885576, 2.599581578680336, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 1.2130621279646343, 2.4968039125840944, 0, 4400, 2, 6, 10, 0]
  - [45, 10, 0.8966614547790378, 1.9119928892971403, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 1.1743291682811197, 2.2715982620609436, 0, 4600, 1, 6, 10, 0]
  - [47, 10, 1.2629143182015306, 2.5246270923605283, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.0489306867600598, 2.5417897743956996, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.1322142314444574, 2.3670364297049433, 0, 4900, 2, 6, 10, 0]
  - [50, 10, 1.6135689501260995, 2.73048573433816, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 1.327518122556247, 2.5581446086189095, 0, 5100, 2, 6, 10, 0]
  - [52, 10, 1.5014313032574154, 3.1084037421148443, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.3399191303392117, 2.715742987806264, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 1.0670073633971153, 2.372372654603434, 0, 5400, 3, 6, 10, 0]
  - [55, 10, 0.8933653939745676, 2.0952255286315946, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.091091617059638, 2.5035315577964226, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 1.0906032188822956, 2.2078434072568287, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 1.2372227018660011, 2.499296496537949, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 1.337898340729462, 2.7295306972165316, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 1.0402339356383534, 2.34052826991643, 0, 6000, 2, 6, 10, 0]
  - [61, 10, 0.9734932907334277, 2.359134482658104, 0, 6100, 2, 6, 10, 0]
  - [62, 10, 0.9772018548103543, 2.2470050004102946, 0, 6200, 2, 6, 10, 0]
  - [63, 10, 1.6935371536742292, 3.240459301012503, 0, 6300, 2, 6, 10, 0]
  - [64, 10, 0.8551085899399462, 2.212201511146458, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 0.8531027535264109, 2.3342087990399847, 0, 6500, 3, 6, 10, 0]
  - [66, 10, 0.519957037525246, 1.565826192328748, 0, 6600, 4, 6, 10, 0]
  - [67, 10, 1.0361851045707997, 2.4007284359540644, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 1.900946488865523, 3.647300079534379, 0, 6800, 2, 6, 10, 0]
  - [69, 10, 2.062612270390604, 3.7843843338999132, 0, 6900, 2, 6, 10, 0]
  - [70, 10, 1.7734416560075887, 3.1522182880195277, 0, 7000, 2, 6, 10, 0]
  - [71, 10, 1.8075954223300987, 3.374375105726159, 0, 7100, 3, 6, 10.01, 0.01]
  - [72, 10, 1.3926831067728613, 2.8327703938044877, 0, 7200, 3, 6, 10, 0]
  - [73, 10, 1.6285227363451773, 3.3592542085856048, 0, 7300, 2, 6, 10, 0]
  - [74, 10, 1.7678396125119962, 3.2933348306971615, 0, 7400, 2, 6, 10, 0]
  - [75, 10, 1.9255840610578863, 3.157371705175838, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 1.4301303253033462, 2.8501060947190675, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 1.7354087878315192, 3.1344674720001766, 0, 7700, 2, 6, 10, 0]
  - [78, 10, 1.682003811850743, 3.113930475340062, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 1.2810514215579605, 2.7513474292099858, 0, 7900, 2, 6, 10.01, 0.01]
  - [80, 10, 1.5759981750810692, 3.0696372406255823, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 1.7631619474156606, 3.314934617015711, 0, 8100, 2, 6, 10, 0]
  - [82, 10, 1.2500565468374654, 2.7949327072693504, 0, 8200, 2, 6, 10, 0]
  - [83, 10, 0.3935068697004336, 1.2947437897330063, 0, 8300, 2, 6, 10, 0]
  - [84, 10, 0.2759035742568479, 1.2346822262386712, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 0.3117789398179828, 1.2722365120934283, 0, 8500, 2, 6, 10, 0]
  - [86, 10, 0.25230622619912524, 1.1397944649057503, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 0.42715039726393444, 1.483151329514576, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 0.830244961591703, 2.062428523258114, 0, 8800, 1, 6, 10, 0]
  - [89, 10, 0.5335987383691656, 1.838806928264523, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 0.5223113418459544, 1.6707795696602432, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 0.24108592635395104, 1.1822324860753357, 0, 9100, 2, 6, 10, 0]
  - [92, 10, 0.35927027897456637, 1.2527307311057607, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 0.3321357564159611, 1.333702979555576, 0, 9300, 1, 6, 10, 0]
  - [94, 10, 0.3449005679288639, 1.3317207113142318, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 0.3381607531802924, 1.21340676473289, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 0.5095036957048109, 1.5892781286799793, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 0.5178281356321163, 1.6686541266545243, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 0.3064301933670389, 1.1655175125700865, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 0.6359123334752458, 1.60951275272047, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 74de407958dfe7da
