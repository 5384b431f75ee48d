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

rng: 16829683233215770606 15746199053131115804 8244450389678082513 7968028797810174440 1423260636357302282 12631763291485074595 5163011004967924960 7815598213372767712 4746662963691419298 17197560369781160575 7726051372438249883 18122674983762736609 17321527507200061446 5529432127263244949 15358657636773860777 12125153266006109438 4332803955618010716 1325271712117953076 4388373512813875375 14542193389130815971 11280245038658377515 275941512155276814 8083435927407404732 18078172504562113225 17403733956998826647 13297838320392235347 17693964987929530453 15021003701218825358 6911235687573438167 9871887553386667236 6513686315962688389 7531430104158962268 3898302113804020850 13578395779594460048 13768894137997828894 15958698352344588256 14135097301297445690 3875061058762462471 16515581330827380693 1688282778480024740 7932815325050608947 7723174630624670922 2445944986936041921 12840588082593412323 11005285175682800240 1101188281650852527 5426302419734297648 12406135561046952831 5664051934077009689 10729498080420669595 14906805656107294392 11105813622943908817 16328749677715659164 8852457545378647560 6169874597895801906 17015424733387349201 1288770926660892406 4577701984402320636 6842599449735124255 12160746954107850804 8964223282965123361 15651376107480915936 568162188962361544 4293723384638159493 4280432476898302690 1337441565772886178 2980624734218443106 8923218603524637441 15136050596784390092 15813801494868403233 11212662430418934564 17644124052817975873 16981557315054294498 17582573694059964603 4358315535284019059 18115367734317480659 13619509094507395985 6619445212300048014 7936673695506696694 15335128686719592331 17680355104887665670 5377002159225645330 13646471897198127796 14097549896145555632 15144725287111370603 11770289003675587787 13817041124695276315 16163945566581740072 10729306896937891831 18257737980886985181 10545361843695886189 4891105691201375543 14574554744757269431 8372372068766488142 3992792781446751823 13769132756079690772 6287525403883744986 2358015190437808535 16615251915281521446 8570798978687123249 1547493357249155386 17679318381155779075 10346734327151849210 12034389556419247276 2972948964766961922 5142606540322284837 10494044647171491952 14293668147492312095 18022429784836427623 6415580305649647965 16372310006159558546 14424548607686162529 7240090237677294332 2531588558995204847 2152603458561597867 6202912461132126382 13841059691590490998 3293319771024810501 7453323435836542086 10016561910998669394 15601386571170574792 2104896815927289674 4914251321114733470 15044291300797526933 4642259043199740740 3298872519223536469 1051727625970569940 5622111968343491997 9072723012002068986 6031360163156700759 10665521204602624795 18193981322675658529 9124516641435648309 17519135115147874695 9241736204516453552 6730330802508653956 343040762455105359 3653680028612431445 14153176868871179504 1857833455234755741 15686540963546433158 787694314827100808 3615487830661725200 17915208225670773367 16503475198933611431 7767197517424526008 9103847055484947833 15099933162392973597 8197189888627476911 14021681157885124636 17494890895126962372 3781624610854333741 14606379200774691241 12804322113018092634 12706522779834009857 16433066743811039230 6120171173797449438 10369934715225448071 6827071519138827573 1032126944482895378 11232453413830213031 16169779478837516042 6184449964144181981 8291981677150787060 8449783433371216613 13039734478743692957 17614181915380614612 5908903866264872622 12921120362926438731 826150976351829047 8609442937252347266 133432069142128140 16034018295115456053 4708474173389848834 2436528118278967778 14789788382467299170 2246053462635173406 14715061111244912497 2132925876891187663 4794844076810061635 9710120654336470667 15400514785775369616 15034705258601516776 6404354124041089904 708885704333243021 373189240487249267 16331025629399121198 9601312984199325219 6806790962115482747 11495019179871269790 10997531367998575782 13035323719214357393 17158486037060410402 15117435721674616981 11119316110309838315 1793698547451178569 1095319688989247617 10032621600053238885 15302016583325056116 10328998107037561563 8741828991960826031 15498923968758927509 10984711841873208858 6023745544364470260 16901591728281332896 8497452750126772552 10383802391793693031 8227624604622279484 10689887207854554710 16739220066677002915 12720124042707036562 11680617088876275267 10008481702025022936 13644611565731929526 9978742051972811084 361258764242391234 17949456054763433059 11293143232639676769 13226537553934777656 18148815781736945435 5792595321546756204 2964782919806249207 11243423023016738448 4065286042384821215 8475131670403080455 1139804658857051218 15916264403523056134 11916398448540299444 8618922571238983593 13620925713664115338 4414403178085282716 16725134462869966601 18162476463631057351 16333501692338091234 14901195008689734108 9378511492255570841 469155216548571754 12454526659922685339 266239107512972702 3003790561033590127 1063794802314125542 14516316819344071141 14641989763892290335 4206650789010235429 18119368709749922917 13306962516639544895 1440931923855045271 16810972964554827031 10057215476711676378 11349611941626319709 8150131763610263207 18220248726832620318 3110172971985564221 14511465021471160786 8836298799164625233 5191801509468392515 5943074576938017317 11209391184604187715 2326700388284268948 2691211573555361349 5926930589010644210 15748632244640831692 1361117149944303400 1140849459097728724 14845113300632773196 10994275334057294647 15464040666708318084 17798435073796773289 14384324769863137587 1422302175692013109 15761149717025167415 2840860098321802285 5035145080067952731 7553214691336043268 17125819774489935390 16387755639820059737 15319318881522122455 13526856394629980538 7302026026802021159 7160402182829049942 17948796423330373652 12103042460783441568 12140072005409131668 16476730986189427857 6907645692098231789 13386949736657776578 17421726483029844575 15150184070007878572 1850846452837865112 13386217605607639015 11376257456490573488 11388113153982339165 3647133953562338887 5028992283296437546 4339674380521618811 14172690465826627140 8467983997870617057 5834706789187340934 3151500603596880040 3590076785241340328 8357375233718317748 5742258920553202187 377291659705130017 14556502724474762283 12142988929286234733 13371806935773870383 14996471090333233094 7274869956486162836 5257997022350714617 4443041382066425173 15279989250203553762 11304512437366188041 164
next_genome_id: 10100
next_species_id: 156
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 9, 20], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 8, 21], [10, 5, 23], [11, 5, 25]]
  splits: [[0, 5, 10], [1, 8, 9], [3, 5, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2225208790739663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4228530809212687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.144304249909403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8631103759727471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2675225338792142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1737416677279207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7010680453600701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.992706576540296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43935428133935384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5945859231634663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.500894983507032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0359114436381045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1516593042082805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14196354817926304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.330647016028934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9725619541737212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.046732449303271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4108742695205608, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4598080490232965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6778611783459887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.144304249909403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8910654690959313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1094189658489648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.066905504407028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11093397985420972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27660868977893965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8619023605587721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.058656627125373895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.370837687389021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0901059910813276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1516593042082805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15313463180186082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1809964140934346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3708727450084321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2480251328650256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3683495157446359, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0190370777753077, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.20907869655885913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.613379602028254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6462063875388395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6922099529005856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1094189658489648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.066905504407028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4177562209077625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.008236357836059582, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1885114597069937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.36355323871336037, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7948421696174455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.906181449402486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18625198259721837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33629353745906626, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1809964140934346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8137643353041664, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.250694988597542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.398211183656364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2589233132697566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4320586847695662, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5323789872383183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4228530809212687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.144304249909403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8910654690959313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12864839025991734, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1737416677279207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.351048630868787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.159597937702516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8619023605587721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6352044642152949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.180401465535414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9407786604241171, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1516593042082805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15313463180186082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4511998337991532, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09296271471336426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8856321485941241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.046732449303271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4108742695205608, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6318595319787832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.602006909905731, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2431273886776797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8910654690959313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1713748926495686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3571566378442035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.351048630868787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.159597937702516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1838572573293179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7469686427632733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4568907861862614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9407786604241171, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1516593042082805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14196354817926304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6598348530716478, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8457739821671214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9267226234886747, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.046732449303271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3835863177941625, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0808655302822446, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.613379602028254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6462063875388395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0970754281444786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1094189658489648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.066905504407028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4177562209077625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27660868977893965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1885114597069937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5296138904229979, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7948421696174455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0901059910813276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18625198259721837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24424052087074377, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1809964140934346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3708727450084321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.250694988597542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.608679055417396, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.6172079127418564, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5931618149203473, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5323789872383183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4228530809212687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.144304249909403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6104227595586441, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2675225338792142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7879505007547425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.351048630868787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.189883941418815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8619023605587721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6352044642152949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.370837687389021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9407786604241171, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1516593042082805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15313463180186082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.361038558569711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8870803279690032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1859763547354736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8548245161498598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5703001364267064, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4108742695205608, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5323789872383183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4228530809212687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1220611391566522, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6922099529005856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1094189658489648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.066905504407028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16305108209543412, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27660868977893965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1885114597069937, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6352044642152949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.248434241369011, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9407786604241171, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2197143802196413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.918977792529788, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.361038558569711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8870803279690032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.250694988597542, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2359863724490574, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.1695541971607115, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4108742695205608, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1171528249290317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4228530809212687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4750036429829396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37691531977134085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7992464412754633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1737416677279207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3465715843342783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.159597937702516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9727923244265253, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7038341295120387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.370837687389021, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0359114436381045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4200036234767272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14196354817926304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.361038558569711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8870803279690032, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9472539584363164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4108742695205608, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.993320230285886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8470151486535364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0739010279427257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49817886109922616, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.002223270486881812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.009898213885873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3465715843342783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.992706576540296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7095960891002491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7038341295120387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5282218830214827, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0359114436381045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4200036234767272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14196354817926304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7232648403105526, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9725619541737212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.827947736181699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4108742695205608, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5323789872383183, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4228530809212687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.144304249909403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8910654690959313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2675225338792142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1737416677279207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.351048630868787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.66061989029797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8619023605587721, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6352044642152949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3619897832248857, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.108645914068695, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.29523061496295977, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15313463180186082, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.361038558569711, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5576477426909184, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3479740148104802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5074709375351212, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.046732449303271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4108742695205608, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2225208790739663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4228530809212687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6462063875388395, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6922099529005856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.656757620856497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.066905504407028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7338060428445645, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.992706576540296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43935428133935384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.058656627125373895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.377685022395398, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0901059910813276, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18625198259721837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14196354817926304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.330647016028934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3708727450084321, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14611324859804709, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.046732449303271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5931618149203473, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.012128378732910061, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.613379602028254, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3193309918635832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6922099529005856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1094189658489648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0262592566461652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.217972175396828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.992706576540296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1782997042130627, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.058656627125373895, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7948421696174455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0359114436381045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4200036234767272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14196354817926304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6024210478805616, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9725619541737212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.7849712247276255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.7694058209490677, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5931618149203473, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.993320230285886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.811094942025107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7083670716274253, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1973006171911329, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2692784650930463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.495017288136731, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3465715843342783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.223215915580797, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2731194002390775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7038341295120387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.6181623165813983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0359114436381045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4200036234767272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4464636102283411, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.330647016028934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9725619541737212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3170432463323649, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.827947736181699, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4108742695205608, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0555188362538703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1235747098806597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4252525113190657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07758092943613362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35718544081601666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3526688924226626, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3536408645523528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5219840434946839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.607752960458098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.866599970126689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3355223202376718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5855227847037472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0385749891457023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0233652992774283, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6095543041707074, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4294107381573261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0031652433835436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6263386048516664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7885405086677798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0193719004026716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3884389269688827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.188013585466181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3795056862236028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.023259380944282856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7697344117093117, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27738029670694386, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07758092943613362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2838259654700763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.92667478077776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43935175996598386, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7885405086677798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3536408645523528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3355223202376718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5675707517076447, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9077713354862664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1809203483183133, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2895796719966026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1746326539755394, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0031652433835436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.03804224768853137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.042588911550296094, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3262776061199186, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3788889640533344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.603671344586554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4705956201469905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2019739261402402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3857961637248972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5855227847037472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1331479194817466, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.671383053637513, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8108349261148334, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07758092943613362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5236075629174073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37754779697338103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.996709101321186, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1455001462834113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0555188362538703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5513251936894648, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23131278540207334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.412618415041663, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07758092943613362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4223151559727905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.519786218901719, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.374894945380417, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8719665109625123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3884389269688827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2019739261402402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9078873673573742, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5855227847037472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1331479194817466, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4252525113190657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35135313927411227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39145919960012276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6745691840628181, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37754779697338103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3536408645523528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3594839991084023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.401942648823181, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.721030466977276, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.824565016838548, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8653494140010637, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5617207555721637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2065452046661452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0031652433835436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14310941385249382, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1752530322632226, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9760405459477786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8261259671929454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.47277129802828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9257089407711375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5106994960880384, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4252525113190657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.837218808026658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6224962424631171, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07758092943613362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0276347353565924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35718544081601666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.673951428091597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6027398879735733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3594839991084023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2950000006456643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8913348348737299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2301923814633724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0385749891457023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4620752931527918, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.025475833234537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2840204873766058, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2065452046661452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0031652433835436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.395528077351773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1358032427217009, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.96710935318281, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.368182407699679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4430563188657604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1289033500903199, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0461266283049202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4054201758359701, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.810608101472239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5813940469908612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.45387023824200123, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08204865631466585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07758092943613362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35718544081601666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0696031774023797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0555188362538703, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5855227847037472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6269759549712384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.2743447501972724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39145919960012276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35718544081601666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.11954285900036984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1446504975574996, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7165053019614633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2296191868061213, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.613356295471073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5765102743250892, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1235747098806597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7533052498788826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5617207555721637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1975016303507312, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4734957096776542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49077116647872787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3625294174097122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.457798443973819, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5025170752823191, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8261259671929454, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1235747098806597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9959783140836765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.6378890351174067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0524707377944722, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07758092943613362, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32975473729291666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.7150013179112074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7984246134509602, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8150633080780049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22944055963308418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.401633935169073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4347911106112683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9419057692301145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8310333780413667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5381364092991308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46127652888450754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39145919960012276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35718544081601666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0403581458744524, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.233753644685958, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3536408645523528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3594839991084023, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.419007837074728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.607752960458098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4727300359658677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1905910771693757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.5503289605462025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4620752931527918, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.599311668572293, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2895796719966026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2065452046661452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0031652433835436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7347770371447828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6263386048516664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7764167577005625, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8495299225211527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.813673171651671, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3884389269688827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7895848041815511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2019739261402402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4551513038557973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04931442212693882, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5811444847369268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4252525113190657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.948663427319831, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1607593790961862, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6657492544919785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37754779697338103, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.3968818292773952, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7885405086677798, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3884389269688827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9760405459477786, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6599916105838508, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1825644265428832, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2301923814633724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3305801052366992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2895796719966026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2065452046661452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5885352664206667, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6263386048516664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.607752960458098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06762828520747516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.081291716076632, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0385749891457023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4252525113190657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9622717386315875, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4606159086295747, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0031652433835436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.8752455637670624, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6693772943167076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.145008724320362, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6418539831048764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7864491494376296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.531520225740862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.509784566272845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25802986265705985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.220013064636601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17612966055738202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.1479587068709725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17093993731659718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8130109012333375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3383089441109193, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6418539831048764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7864491494376296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2951147056815088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.509784566272845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5021918567913295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9287413905238908, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4284008051788133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3009390817440112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36305363969424376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8130109012333375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3383089441109193, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2856128676480614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8643438946629622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1356067734326372, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18260368056248494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2345538789131243, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8592412510065401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4896884958216248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1875497749946981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.734421241604895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6624063638287034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0072457176079888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17612966055738202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.2436939992552367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9893837172043871, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3645655565092354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1161493571709693, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.43415145830168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7864491494376296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19193646746942356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.05307129897203655, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25802986265705985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.891670378145519, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2612755234275772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.220013064636601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17612966055738202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.453758193102401, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06201128678403202, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.751816987012379, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.9856463499564834, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6418539831048764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7864491494376296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.4428308985679206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.531520225740862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8007489502644554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2483145852797981, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9639373443360805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11711605301126463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25802986265705985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46043950642353004, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.220013064636601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6847308716765849, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17612966055738202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.1479587068709725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.309775835887975, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8130109012333375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3383089441109193, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.176153945067531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08483354276876576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15423249764909797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8338762297811975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.063064967630228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8592412510065401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06535655103160448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2567231641823176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48583531559080817, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.586631086882099, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6624063638287034, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0072457176079888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9100654297389825, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45899967418519233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6113957481395618, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9225364945135349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8255252984621337, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1498556948394714, enabled: true}
  - id: 10039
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
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.5112488883152975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2919328795069056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4845745467238478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19527497939004856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.509784566272845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7631876701116975, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6654628722667237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2196280787219018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12797776227216584, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4284008051788133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.025968924659806714, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.36305363969424376, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8130109012333375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3383089441109193, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.158324379309058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.139452815075092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0449467596802004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7869481249944772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.607752960458098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6956459033665513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11590303050272946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6422592485338177, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.927357509038985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4804901655497906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2065452046661452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18532718562167932, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.607445476581109, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04460420675857793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6263386048516664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7211233414335965, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.176153945067531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15423249764909797, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.013714746032499586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.063064967630228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.607752960458098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13244519554724943, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25802986265705985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.994934140722393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6422592485338177, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9576863482479365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.642596738497537, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42667559698421675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14611192411415613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.13149399743898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04460420675857793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6263386048516664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.99085876011828, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7596015122088713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.08483354276876576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46307967471019784, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9172751326138391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2263708238415214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4896884958216248, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21390924487256183, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9429942778989695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.45766546409897, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3636829272654714, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38735274706136835, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45899967418519233, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6250908148753225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9225364945135349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5117263895682935, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7596015122088713, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7864491494376296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.531520225740862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.018001088728098247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22653673946392108, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5268630169464774, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4034411584003976, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17612966055738202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.8316468830570747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4622762864923734, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8130109012333375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.158324379309058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.139452815075092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.013714746032499586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.509784566272845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5313570629211635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25802986265705985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9659311157938384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.220013064636601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6166296177740862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11493580551794128, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11875111965783458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.13149399743898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17093993731659718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.788310982656785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3383089441109193, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5350115199775662, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.139452815075092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2294876215455645, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9112228952069388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2952972802881775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.5710543225249953, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0644383131967694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5720939496224031, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4804901655497906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5263925382979062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2065452046661452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11875111965783458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.835670820930552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9398175315739306, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5222248930915552, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.99085876011828, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.158324379309058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.139452815075092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.013714746032499586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.607752960458098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.402472633974556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9672311640901914, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6422592485338177, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.220013064636601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7810394153431504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2065452046661452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11875111965783458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.13149399743898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04460420675857793, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6263386048516664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.99085876011828, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6418539831048764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4503233308313295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.531520225740862, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.509784566272845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25802986265705985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1624191152388453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.220013064636601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7071945242652455, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17612966055738202, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.1479587068709725, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17093993731659718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8130109012333375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.3383089441109193, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.158324379309058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.139452815075092, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.013714746032499586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.607752960458098, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25802986265705985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.681331498903221, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4546699722342304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.220013064636601, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3126880952929185, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8157884363207946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2065452046661452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11875111965783458, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -5.13149399743898, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6856124112459554, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.13199582804388688, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7676114506937304, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.195276661289575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10089885339805321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9716490254447241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4214464501931362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.038238105076859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08105634531261763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2952990079759514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8884824003195532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39145919960012276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22905276063481006, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.021669405624879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0532447451257516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5104704399908443, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9202284982704674, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20116478932397763, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9716490254447241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.47405650324783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.53118249170037, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5619320983772886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.353402311012041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5889782941055751, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.211076969882722, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1233581124093588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39145919960012276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.22905276063481006, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8472894824152702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4245568494085028, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3472834757248364, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.519372332420354, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.321774504426884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4290167160651839, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3264569153737282, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.4504806982251846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0927404702041783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.17231247260696836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5619320983772886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.353402311012041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2633241576791593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2529286073960837, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4252525113190657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0839025337443382, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.34759946385433027, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3904660898800081, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8472894824152702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.018509826010439184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6902269985134374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3472834757248364, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7599997940657834, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10089885339805321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9716490254447241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7007183752616672, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04606115710836217, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1523601306074951, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31140342056679154, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.013887366163045, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8884824003195532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8200952954645746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3205514345588478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39145919960012276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07132822065075525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5271929311891492, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0532447451257516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0109367161806309, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.176153945067531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.12418447841483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.030020963880210638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3036471653448138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1931854185559763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5418706398016235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.241121941325513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2263708238415214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9610412795387389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7064887706187526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9905631798864907, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16357236683043186, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0972892289671248, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8392643145620837, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.027019146574398523, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.616717362947508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.40416046567323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.051078186770564686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4597715895829773, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6932100289436254, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.176153945067531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7623805892372995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14979200054498357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9701789540298811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.063064967630228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5418706398016235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8949938063113502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2263708238415214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0203278909566604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7064887706187526, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9905631798864907, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4604705273987872, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4753225033997563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0072457176079888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2334929598942891, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.616717362947508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.40416046567323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.051078186770564686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1555671326957557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8984984344973634, enabled: true}
  - id: 10055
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
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.176153945067531, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9967236952478326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.030020963880210638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3036471653448138, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.063064967630228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5418706398016235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3444480419534695, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.41352770727378446, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0035675711753687, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.360720579215121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9905631798864907, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.182353196099978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4753225033997563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9660411157661326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1724519065897453, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.616717362947508, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.40416046567323, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.051078186770564686, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0626625216594494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1551930200815215, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6666916451091764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.195276661289575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10089885339805321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39649133617855475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.872872053838765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4080020427707254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.956234759403259, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08105634531261763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8544685525939155, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6986477556677237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.063422477314341, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07223559480164413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2776046357564068, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7582304971415323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8972255344585363, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11133344782603213, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3721022834735228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7118073745547258, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2225208790739663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.352775399051331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09086472131166246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1458478736643745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30213780679892244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5575498402865157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8454205898842226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1259406890494128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3740392018058585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5945859231634663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8156776015373023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9259085572742798, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4435417905240892, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.801810443501763, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1809964140934346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9725619541737212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7822519855881406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.154510848062399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5931618149203473, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9059838189621026, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.352775399051331, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.622642470507027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1458478736643745, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.877460182177872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5575498402865157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3465715843342783, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4571573928323667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2731194002390775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.487690923164611, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2119564895211075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0508211137108474, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34904462993250907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.714547157983822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.53297098401774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0023144480708188, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.154510848062399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5931618149203473, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0106909869794496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9452056251195162, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.09086472131166246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8000304720846803, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7435142390583311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.567112706721584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.222262994165003, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8781214899395593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.891691992915846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5945859231634663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9423293731261253, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.229338362097637, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18625198259721837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.801810443501763, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1809964140934346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9725619541737212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4625075263522445, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.154510848062399, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6817003906437991, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.195276661289575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10089885339805321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5966553276044614, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8654568818889283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.038238105076859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08105634531261763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8992373613045865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8884824003195532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7444656893933996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07223559480164413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7582304971415323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.021669405624879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3015324189222417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0532447451257516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3708609674623344, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.43260004478557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.964188715613985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.603671344586554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1352403000353908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5494950375382057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7956932277866624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46426944291314987, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3435118571359705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8752659898037984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.02100386175609298, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5230320430593784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35718544081601666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8890805934756263, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.43260004478557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5571817450545027, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.603671344586554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6801727468076595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5494950375382057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3396666638656431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7956932277866624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3435118571359705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8455013019682711, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39145919960012276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.163772325499865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2598797334554912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35718544081601666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8890805934756263, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16717916734307248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03381860864588715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.603671344586554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6801727468076595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5494950375382057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6523701611194623, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9279269664650114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7956932277866624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3435118571359705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7479349934465644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6608576057575448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0756082297578056, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3114745059739047, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8890805934756263, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.43260004478557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.964188715613985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10089885339805321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14587299666347758, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5494950375382057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.038238105076859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09960505022792909, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3273132919720116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3435118571359705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.6480478633317697, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8382168985994076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.021669405624879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3015324189222417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0532447451257516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3708609674623344, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.43260004478557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.964188715613985, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.603671344586554, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6801727468076595, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5494950375382057, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7956932277866624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6728325403776505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21425717703507272, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3435118571359705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7479349934465644, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39145919960012276, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35718544081601666, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8890805934756263, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6289909285449335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.195276661289575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10089885339805321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.37777176290079223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9695338625740613, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.038238105076859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.08105634531261763, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8992373613045865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8884824003195532, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7444656893933996, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07223559480164413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33615298983961595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.021669405624879, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3015324189222417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0532447451257516, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4821087588291664, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4694549449436038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8737737361704654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19902607323082067, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12038918840727786, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2225796190706566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.757385379477969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7956932277866624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3435118571359705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.0480497324840776, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7238237960327765, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.397249264767505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8546296553969666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.559561528219358, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1270755486482862, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3708609674623344, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.195276661289575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10089885339805321, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.23988259841039472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8654568818889283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.038238105076859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7956932277866624, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3435118571359705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31691073655545277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.07223559480164413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7582304971415323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3015324189222417, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.8890805934756263, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7672442603119864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9294232160047402, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9535707766198365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.508603498211247, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5287927582069637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2220529762363175, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.361046024403669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5267055438050998, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5092770102628734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6641061225690682, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7602122467473514, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6059223443202146, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6382702015673236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3297915518532812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3472834757248364, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20742928756086287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5535453334119234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.019760286214013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9351550789800109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.361046024403669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.11972527292986768, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6859480377722118, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1195436068145994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4583651433591367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5400943723862033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.005430529979549622, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.28709916927179, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.019760286214013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112175805614325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2181519711822548, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5594090876148337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1195436068145994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.800909123469971, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.613486763314676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5855181215067375, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.019760286214013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112175805614325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.361046024403669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07664534901186373, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8321660233245323, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1195436068145994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3568496760464828, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4583651433591367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2896230908549327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8065178331619391, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.205110671055958, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.019760286214013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112175805614325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4959364413945504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9015566123762935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.361046024403669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.30567273054512656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6499158652508776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24498859035050807, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4583651433591367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05369763741850181, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.118858168519738, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5016903270950794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112175805614325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3962517508769611, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.4193303648037556, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1195436068145994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4583651433591367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11001609690460357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11741808374573684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.675532241569516, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.760172189737325, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.019760286214013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3759809853240804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8124477678140845, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1195436068145994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4583651433591367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.278803223721542, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15413059703788975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09035356302824088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8663971808014606, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25512633965777376, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.142241620149023, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.778233677034366, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1195436068145994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6220026370008389, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4583651433591367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3045186531060023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8623854352685747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1928761239481793, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0203773018417146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41462780267751403, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.361046024403669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8713806788415709, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1195436068145994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.03974287596751319, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4583651433591367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.405098429628846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.019760286214013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112175805614325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.361046024403669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40803433625577434, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3621135155295915, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.28717727137637744, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7232486680472467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.9363403115788804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.2261889325710214, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.421423785611454, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.019760286214013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112175805614325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8687698120826903, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9793511209963921, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6701365915370242, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7719219830817285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4583651433591367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.278651417856771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7127520375110612, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47059314811318886, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6019215933337456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112175805614325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3503049531978022, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.361046024403669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.01222013536979416, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11864680733092159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1195436068145994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6111801825593376, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3739096898662737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.4583651433591367, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30566838745224256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.406007940133798, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.019760286214013, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40112175805614325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.361046024403669, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3905495838981703, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1195436068145994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41619695396254675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.9910218977325327, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3139348645019664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.494425809994573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5735419096879795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.601824124213435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9137467478686532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9522983968375904, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16261866632400235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0500685795544311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.786353051217319, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6910040450082429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9156734303558689, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5247924514791444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13038961306355448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2410203895667227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.027189602873594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07456243894984504, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3139348645019664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.404915321616045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.494425809994573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5735419096879795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.372065633849716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9137467478686532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.972011298036797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35109443747903596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0500685795544311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3879280844870272, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6910040450082429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8371770348792196, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5247924514791444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2198067321211845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7932874947079585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09021272969317302, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.817544108863457, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.01322181221069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5683363274171974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4455616658457893, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5735419096879795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.372065633849716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8461979929404055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.972011298036797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2157911576300587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0500685795544311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.786353051217319, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6910040450082429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.043954816865809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0135653510658003, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13038961306355448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2410203895667227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28446924202565754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.027189602873594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.921254471852011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3139348645019664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37925312582179826, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4561012679310026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.372065633849716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9137467478686532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.972011298036797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4097136758604779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0500685795544311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.786353051217319, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.8492103264284494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.579951000569886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4058061846199102, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8299050084593922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2410203895667227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.027189602873594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.921254471852011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3139348645019664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.494425809994573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.383865010392716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.372065633849716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9137467478686532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.972011298036797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4097136758604779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0500685795544311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.786353051217319, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.253870339452152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.579951000569886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.33628834422934206, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13038961306355448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2410203895667227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.027189602873594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.921254471852011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4798163535667351, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7264082250374253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20799923652910812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5735419096879795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.372065633849716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7146683078977034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.62757248151562, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4097136758604779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0500685795544311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.786353051217319, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6910040450082429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.579951000569886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5247924514791444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13038961306355448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2410203895667227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.027189602873594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.921254471852011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1612507042882281, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8221863924898016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5735419096879795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7172940704332498, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6908344828900612, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.44486615171413657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4097136758604779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0500685795544311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.613854387156485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6910040450082429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.579951000569886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4351254691681152, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5247924514791444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12786273595238676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2410203895667227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1665966276068076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7584923524077605, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3139348645019664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.494425809994573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7370618753460628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3325203499057139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9137467478686532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2598905673504146, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4697402258915662, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0500685795544311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.67915202784467, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6910040450082429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.579951000569886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5247924514791444, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3992897059894964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2410203895667227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.027189602873594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.921254471852011, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3139348645019664, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2767940005169907, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.494425809994573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7859022805268085, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5499261294339686, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9137467478686532, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.972011298036797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4097136758604779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0500685795544311, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14682626425011414, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6910040450082429, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.579951000569886, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7467813293738832, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13038961306355448, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2410203895667227, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.15201066195117763, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.027189602873594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09308933139563469, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.001797577728342, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.625274128326622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5604496539733335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0078047287371437, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2116193490512213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.390718237661406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1374009681415513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0266581812111528, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.272870381748928, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16443206089134188, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7978364965923463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9376737384207856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13643483822894353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.335083622486049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9113086280861478, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7053981022794278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.865006928804722, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.8899223841964536, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5604496539733335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48928173564635524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.390718237661406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.7951359926575527, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3402514838619493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.977674197714739, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.188822753814379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7978364965923463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9376737384207856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8502173901456421, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13643483822894353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.335083622486049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0345326151803016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.556326616304154, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.625274128326622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5604496539733335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05476557098049328, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.511185635155837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1374009681415513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5406629506547298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3402514838619493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6642612117227085, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.188822753814379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5275569656223458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.283996532957265, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8735358676427643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13643483822894353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.335083622486049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02236859547817116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0345326151803016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.556326616304154, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.7710060746472656, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5604496539733335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.02176256413529895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.390718237661406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0066480130515494, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3402514838619493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.333477311741678, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.188822753814379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.572170063632563, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.627914092535925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5411633234483675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4976452362939459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5109220551475326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.335083622486049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6306967995101356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0345326151803016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.224172211345337, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.625274128326622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5604496539733335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2116193490512213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.390718237661406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1374009681415513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3402514838619493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.188822753814379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7978364965923463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.618538515913899, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13643483822894353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8791366215937116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.335083622486049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8986871676953136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.556326616304154, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.625274128326622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5604496539733335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3237131158925901, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.390718237661406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1374009681415513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6509000530944603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.027760217905564516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4590475134044535, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.188822753814379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8136968015362305, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9376737384207856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6638802906418036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.335083622486049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0345326151803016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.556326616304154, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.625274128326622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5604496539733335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05166922704926047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2116193490512213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9242751268917733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1374009681415513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3402514838619493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.9379800666177367, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7978364965923463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9376737384207856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13643483822894353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.335083622486049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4731834300568036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0345326151803016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5942849100168803, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.625274128326622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6085138886889299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18921279856803053, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.390718237661406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1374009681415513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12841808919285502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3402514838619493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4120819359894985, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.188822753814379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9688697335713679, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.9376737384207856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13643483822894353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1722084380780187, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.335083622486049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.09586620151052722, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0345326151803016, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3362271211638145, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.296519267148873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5604496539733335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2116193490512213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9648568700793563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1374009681415513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3301383885968482, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3402514838619493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.188822753814379, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7978364965923463, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.799361267581865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1868483386620241, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13643483822894353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -4.701578631081539, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2164563297462763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.556326616304154, enabled: true}
species:
  - id: 32
    best_fitness: 19.751056950008955
    last_improved: 85
    created: 21
    members: [10000, 10001, 10003, 10004, 10006, 10007, 10008, 10009, 10010, 10011, 10012]
    representative:
      id: 9918
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.43929039773933565, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.4228530809212687, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.144304249909403, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7686841715044969, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8199597361488178, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.1737416677279207, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.351048630868787, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.4700699885994064, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.43935428133935384, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5668224586524422, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.500894983507032, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1583691888417118, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.1516593042082805, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.15313463180186082, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.9499053883089721, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8870803279690032, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8856321485941241, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.658910795271239, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.11188707877244, enabled: true}
  - id: 108
    best_fitness: 15.392964787028571
    last_improved: 86
    created: 76
    members: [10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10030, 10032, 10034, 10036, 10061, 10062, 10063, 10065, 10068, 10072]
    representative:
      id: 9933
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.5211000369150938, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5385204514142747, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.10543198414131466, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0555188362538703, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9543144319174126, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.2079038107459814, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.917184669290329, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1235747098806597, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.4252525113190657, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.23484031952597637, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3039159368480144, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2582687834686894, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.297403153999203, enabled: true}
  - id: 127
    best_fitness: 14.62706690180542
    last_improved: 93
    created: 91
    members: [10029, 10033, 10035, 10039, 10040, 10041, 10043, 10044, 10045, 10046, 10047, 10048, 10054, 10076, 10081, 10086, 10087, 10088, 10091, 10092, 10095]
    representative:
      id: 9971
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 3.233753644685958, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.3943484451367287, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.4845745467238478, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.19527497939004856, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2987893297414552, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.313120139553866, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.4097136758604779, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.709664610675748, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.570961128648197, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6848714518214001, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.592743950213118, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.665437238958289, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0452564759454295, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.33465598099513094, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0031652433835436, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.9841064543137796, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8412006497312395, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.628325161297326, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 137
    best_fitness: 1.7587433458602857
    last_improved: 99
    created: 97
    members: [10049, 10050, 10052, 10056, 10060, 10064, 10066, 10067]
    representative:
      id: 9935
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.195276661289575, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.10089885339805321, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9716490254447241, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4214464501931362, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.038238105076859, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.08105634531261763, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.2952990079759514, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8884824003195532, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.2649167065104425, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.39145919960012276, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.22905276063481006, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.021669405624879, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.11002136018151099, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0532447451257516, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5104704399908443, enabled: true}
  - id: 139
    best_fitness: 6.025386928698007
    last_improved: 98
    created: 97
    members: [10038, 10042, 10053, 10055]
    representative:
      id: 9991
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.176153945067531, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.0765035200639994, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.04610928501052252, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.3036471653448138, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4903932257754735, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9998642543957756, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2263708238415214, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0203278909566604, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9429942778989695, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.6845742065750684, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.6624063638287034, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0072457176079888, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7923036644811716, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8938644636608226, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.40416046567323, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.08892667981089028, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4597715895829773, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.4562736283473394, enabled: true}
  - id: 144
    best_fitness: 0.7863890685846566
    last_improved: 99
    created: 99
    members: [10013, 10057, 10058, 10059]
    representative:
      id: 9912
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.2225208790739663, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.352775399051331, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.09086472131166246, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1458478736643745, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.061017368042376674, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5575498402865157, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.3465715843342783, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.2036160007990409, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2731194002390775, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5945859231634663, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.2119564895211075, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.9259085572742798, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.18625198259721837, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.801810443501763, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1809964140934346, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9725619541737212, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.154510848062399, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5931618149203473, enabled: true}
  - id: 146
    best_fitness: 6.750565586301782
    last_improved: 99
    created: 99
    members: [10077]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.30621835798493, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.30656093239417714, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.44956595388945864, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.912487477607089, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.002809114823783, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.8993411931592905, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3106741122569792, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1284882907148734, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.6628836161761935, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4166868814047098, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.382560089946716, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.1796580083388699, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.64493528391872, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.35718544081601666, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.03386523319778667, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9359860265853577, enabled: true}
  - id: 147
    best_fitness: 3.4241914320032327
    last_improved: 99
    created: 99
    members: [10031, 10082]
    representative:
      id: 9962
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3139348645019664, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.087593813243097, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.33656356773107654, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.6814342323218454, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1121824278548065, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4062931182562866, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3553374459515204, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.9429942778989695, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.06548449491482056, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6911564335529188, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.075964022609817, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.0031652433835436, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6521303862939277, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6263386048516664, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
  - id: 148
    best_fitness: 1.1908758708471223
    last_improved: 99
    created: 99
    members: [10093, 10094, 10096, 10097, 10098, 10099]
    representative:
      id: 9977
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.625274128326622, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.5604496539733335, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8912590768534079, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.2116193490512213, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.390718237661406, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1374009681415513, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5410842155363451, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.19099124614486362, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.3402514838619493, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.0487331900133032, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.188822753814379, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7978364965923463, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.9376737384207856, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8409227740484745, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.13643483822894353, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -4.335083622486049, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.4054991418607013, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0345326151803016, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.556326616304154, enabled: true}
  - id: 150
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10002, 10005]
    representative:
      id: 10002
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.20907869655885913, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.613379602028254, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6462063875388395, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6922099529005856, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1094189658489648, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.066905504407028, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4177562209077625, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.008236357836059582, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1885114597069937, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.36355323871336037, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7948421696174455, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.906181449402486, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.18625198259721837, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.33629353745906626, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.1809964140934346, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8137643353041664, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.250694988597542, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.398211183656364, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.2589233132697566, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4320586847695662, enabled: true}
  - id: 151
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10037]
    representative:
      id: 10037
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.6418539831048764, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.7864491494376296, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.4428308985679206, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.531520225740862, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8007489502644554, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2483145852797981, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9639373443360805, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.11711605301126463, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.25802986265705985, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.46043950642353004, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.04999897411232679, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.220013064636601, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6847308716765849, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.17612966055738202, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7052837624708714, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -4.1479587068709725, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.309775835887975, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8130109012333375, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.3383089441109193, enabled: true}
  - id: 152
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10051]
    representative:
      id: 10051
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.519372332420354, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.321774504426884, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4290167160651839, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3264569153737282, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.4504806982251846, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.0927404702041783, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.17231247260696836, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5619320983772886, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.353402311012041, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2633241576791593, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2529286073960837, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.4252525113190657, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0839025337443382, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5475485454014328, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.34759946385433027, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.3904660898800081, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8472894824152702, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.018509826010439184, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6902269985134374, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3472834757248364, enabled: true}
  - id: 153
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10069]
    representative:
      id: 10069
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6249661154762922, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7672442603119864, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9294232160047402, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.517266143388511, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.9535707766198365, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 4.508603498211247, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5287927582069637, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2220529762363175, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.361046024403669, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0768761281146115, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5267055438050998, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.5092770102628734, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6641061225690682, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7602122467473514, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.6059223443202146, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6382702015673236, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3297915518532812, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3472834757248364, enabled: true}
  - id: 154
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10070, 10071, 10073, 10074, 10075, 10078, 10079, 10080]
    representative:
      id: 10070
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.20742928756086287, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.439229911947424, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5535453334119234, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.14532596729485292, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.284945683731065, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.019760286214013, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9351550789800109, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5980676665880668, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.05257640781522854, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.361046024403669, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.11972527292986768, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.6859480377722118, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6316778678381595, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.1195436068145994, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5325448468730811, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7829293538446528, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -3.4583651433591367, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5400943723862033, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.005430529979549622, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.7961181153897976, enabled: true}
  - id: 155
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10083, 10084, 10085, 10089, 10090]
    representative:
      id: 10083
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3139348645019664, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.404915321616045, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.494425809994573, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5735419096879795, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.372065633849716, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.9137467478686532, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.972011298036797, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.35109443747903596, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.0500685795544311, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.3879280844870272, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.6910040450082429, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.8371770348792196, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3653370672175111, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.5247924514791444, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2198067321211845, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7932874947079585, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.09021272969317302, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.817544108863457, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.01322181221069, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.12994139308395, enabled: true}
champion:
  fitness: 19.751056950008955
  generation: 85
  genome:
    id: 8502
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2225208790739663, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4228530809212687, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.144304249909403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8631103759727471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2675225338792142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1737416677279207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7010680453600701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.992706576540296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43935428133935384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5945859231634663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.500894983507032, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0359114436381045, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1516593042082805, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14196354817926304, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.330647016028934, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9725619541737212, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08136633900504, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8745313908602977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.046732449303271, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4108742695205608, enabled: true}
history:
  - [0, 0.2814923405705798, 0.0029081605739403934, 0.028014092979145373, 0, 34, 2, 6, 20, 0]
  - [1, 1.986579159863664, 0.04238552204031341, 0.2505655754225443, 0, 130, 4, 6, 20, 0]
  - [2, 4.3886485161419815, 0.10734041472974579, 0.5213880205591558, 0, 260, 3, 6, 20, 0]
  - [3, 6.803382865151427, 0.2587916948777798, 0.9843545882725646, 0, 399, 6, 6, 20.01, 0.01]
  - [4, 8.890399483261174, 0.28573886875706245, 1.2488474009304709, 0, 428, 8, 6, 20, 0]
  - [5, 8.890399483261174, 0.30744961507628554, 1.1481495178015437, 0, 500, 6, 6, 20, 0]
  - [6, 16.096982000217345, 1.128440982595463, 2.725554196379901, 0, 637, 6, 6, 20, 0]
  - [7, 16.59278088576423, 1.1508194966774596, 2.6723228652242725, 0, 766, 7, 6, 20, 0]
  - [8, 16.59278088576423, 0.8632654756032012, 1.9796592245604074, 0, 825, 6, 6, 20, 0]
  - [9, 16.59278088576423, 1.3990306511705572, 2.650536448538608, 0, 933, 4, 6, 20, 0]
  - [10, 16.59278088576423, 1.0091949275019645, 2.284064958646869, 0, 1000, 6, 6, 20.01, 0.01]
  - [11, 16.59278088576423, 0.7365594247775601, 2.016714140977371, 0, 1123, 7, 6, 20, 0]
  - [12, 16.59278088576423, 0.9975353684956054, 2.269987839561555, 0, 1200, 5, 6, 20, 0]
  - [13, 16.59278088576423, 1.1998121789154845, 2.6783306749919724, 0, 1336, 6, 6, 20, 0]
  - [14, 16.59278088576423, 1.646019886395309, 3.274272659613543, 0, 1400, 6, 6, 20, 0]
  - [15, 16.59278088576423, 1.0916239046385383, 2.566616399654751, 0, 1507, 6, 6, 20, 0]
  - [16, 16.59278088576423, 1.613438748629566, 3.0529846596307464, 0, 1600, 6, 6, 20, 0]
  - [17, 16.59278088576423, 1.5362084733382946, 2.695689803698984, 0, 1700, 6, 6, 20, 0]
  - [18, 16.59278088576423, 1.1287712785116437, 2.413366112033293, 0, 1800, 5, 6, 20, 0]
  - [19, 16.59278088576423, 1.0748008635452557, 2.336607878941078, 0, 1955, 5, 6, 20, 0]
  - [20, 16.59278088576423, 1.5382474449380792, 2.76718365461799, 0, 2000, 6, 6, 20, 0]
  - [21, 16.59278088576423, 1.5157226713358094, 2.9908293927044163, 0, 2100, 9, 6, 20, 0]
  - [22, 16.59278088576423, 1.7700583030455481, 3.1089760238903756, 0, 2200, 7, 6, 20, 0]
  - [23, 16.59278088576423, 1.315237394140369, 2.7854432993802045, 0, 2300, 10, 6, 20, 0]
  - [24, 11.605092752319557, 1.3030356784064634, 2.717810883721928, 0, 2408, 7, 6, 20, 0]
  - [25, 11.605092752319557, 1.409767577555442, 2.724881492711829, 0, 2500, 7, 6, 20, 0]
  - [26, 11.605092752319557, 1.2526803422267558, 2.3765965157506956, 0, 2600, 7, 6, 20, 0]
  - [27, 11.605092752319557, 1.1085348100746462, 2.117819008016919, 0, 2700, 7, 6, 20, 0]
  - [28, 11.605092752319557, 1.4553029317134505, 2.5729468787194216, 0, 2800, 7, 6, 20, 0]
  - [29, 11.605092752319557, 1.2652784150130154, 2.372865966337726, 0, 2900, 7, 6, 20, 0]
  - [30, 11.605092752319557, 1.3565117592766875, 2.502079921250535, 0, 3000, 6, 6, 20, 0]
  - [31, 11.605092752319557, 1.55642586557127, 2.4785300315255796, 0, 3100, 6, 6, 20, 0]
  - [32, 11.605092752319557, 1.3112613064128622, 2.53221852197784, 0, 3200, 10, 6, 20, 0]
  - [33, 11.605092752319557, 1.5916046474470054, 2.6210957787371356, 0, 3300, 6, 6, 20, 0]
  - [34, 11.605092752319557, 1.4845796094897041, 2.5779644544682845, 0, 3400, 7, 6, 20, 0]
  - [35, 11.877756252590759, 2.0519780587387704, 3.2937480528473015, 0, 3584, 6, 6, 20, 0]
  - [36, 11.877756252590759, 1.3549381303733694, 2.421386113480667, 0, 3673, 5, 6, 20, 0]
  - [37, 11.877756252590759, 1.4774066406653459, 2.6177561193262604, 0, 3783, 7, 6, 20, 0]
  - [38, 11.877756252590759, 1.6524788076769539, 2.744153907610821, 0, 3875, 4, 6, 20, 0]
  - [39, 11.918127046739874, 1.7544335472315133, 3.1361369004779522, 0, 3996, 4, 6, 20, 0]
  - [40, 12.06612231907515, 2.147760641544738, 3.484762480068079, 0, 4074, 5, 6, 20, 0]
  - [41, 12.06612231907515, 1.4838879462071721, 2.9293881371065478, 0, 4157, 8, 6, 20, 0]
  - [42, 12.06612231907515, 1.7558292320351583, 2.932437403434499, 0, 4254, 9, 6, 20, 0]
  - [43, 12.06612231907515, 1.8431896889029376, 3.0236110757272496, 0, 4347, 10, 6, 20, 0]
  - [44, 12.06612231907515, 2.1353101953568525, 3.358519057421541, 0, 4428, 9, 6, 20, 0]
  - [45, 12.06612231907515, 2.0862523907958312, 3.2375972860510003, 0, 4539, 9, 6, 20, 0]
  - [46, 12.06612231907515, 1.9086736300704439, 3.023718799598792, 0, 4639, 8, 6, 20, 0]
  - [47, 12.06612231907515, 2.2331737147373736, 3.4053639563622764, 0, 4743, 9, 6, 20, 0]
  - [48, 12.06612231907515, 1.6835711868983716, 2.9501915321710075, 0, 4824, 7, 6, 20, 0]
  - [49, 12.06612231907515, 1.5047957976338475, 2.799022520649106, 0, 4934, 7, 6, 20, 0]
  - [50, 12.06612231907515, 1.5773251956446281, 2.9536097327593795, 0, 5043, 8, 6, 20, 0]
  - [51, 12.06612231907515, 1.892594081990075, 3.084178828728332, 0, 5132, 9, 6, 20, 0]
  - [52, 14.070502368203986, 2.4911657792693522, 3.78136306413513, 0, 5255, 8, 6, 20, 0]
  - [53, 14.070502368203986, 2.3352430092876415, 3.540449934034062, 0, 5329, 7, 6, 20, 0]
  - [54, 15.503545844255367, 1.7537702574513319, 3.4632163335975377, 0, 5474, 8, 6, 20, 0]
  - [55, 15.503545844255367, 1.4575673174950265, 3.098602372022777, 0, 5550, 8, 6, 20, 0]
  - [56, 15.503545844255367, 2.7738207062897344, 4.090325912642685, 0, 5644, 5, 6, 20, 0]
  - [57, 18.789371829697338, 2.184159434464419, 4.286956879523086, 0, 5706, 7, 6, 20, 0]
  - [58, 18.789371829697338, 2.2323476706061474, 3.95531253682436, 0, 5800, 7, 6, 20, 0]
  - [59, 18.789371829697338, 2.1357056079112366, 3.9902504158098697, 0, 5900, 8, 6, 20, 0]
  - [60, 18.789371829697338, 2.04267780646431, 4.089991202696285, 0, 6000, 7, 6, 20, 0]
  - [61, 18.789371829697338, 2.0517809353259593, 4.017496138507783, 0, 6100, 8, 6, 20, 0]
  - [62, 18.789371829697338, 2.281083715181683, 4.039245337662773, 0, 6200, 8, 6, 20, 0]
  - [63, 18.789371829697338, 2.195939839428155, 3.993231584437471, 0, 6300, 10, 6, 20, 0]
  - [64, 18.789371829697338, 1.786314434091325, 3.7746936682310315, 0, 6400, 11, 6, 20, 0]
  - [65, 18.789371829697338, 2.2478202086869583, 4.211032842830399, 0, 6500, 10, 6, 20, 0]
  - [66, 18.789371829697338, 2.37903172665748, 4.405519852150199, 0, 6600, 10, 6, 20, 0]
  - [67, 18.789371829697338, 2.4069714192282605, 4.164448917374514, 0, 6700, 9, 6, 20, 0]
  - [68, 18.789371829697338, 2.443320225283782, 4.239391805500888, 0, 6800, 10, 6, 20, 0]
  - [69, 18.789371829697338, 2.526035718572649, 4.4974330311760315, 0, 6900, 7, 6, 20, 0]
  - [70, 18.789371829697338, 2.245846279404619, 4.003511218660527, 0, 7000, 8, 6, 20, 0]
  - [71, 18.789371829697338, 2.4025572173990404, 4.1895486547029765, 0, 7100, 8, 6, 20, 0]
  - [72, 18.789371829697338, 2.384623420524407, 4.07270707698906, 0, 7200, 7, 6, 20, 0]
  - [73, 18.789371829697338, 2.171752496151399, 3.9666978369171915, 0, 7300, 6, 6, 20, 0]
  - [74, 18.789371829697338, 2.2344552078500493, 4.115317348754286, 0, 7400, 6, 6, 20, 0]
  - [75, 18.789371829697338, 1.8467432602013307, 3.8387475974021994, 0, 7500, 8, 6, 20, 0]
  - [76, 18.789371829697338, 2.019727383274743, 3.8755312251069145, 0, 7600, 10, 6, 20, 0]
  - [77, 18.789371829697338, 1.8008100695321785, 3.511148940535896, 0, 7700, 7, 6, 20, 0]
  - [78, 18.789371829697338, 1.7360330173692535, 3.5035008471600335, 0, 7800, 8, 6, 20, 0]
  - [79, 19.26398604661127, 2.483315482443787, 4.160846855004459, 0, 7953, 7, 6, 20, 0]
  - [80, 19.26398604661127, 2.186781490423604, 4.375119632701484, 0, 8084, 8, 6, 20, 0]
  - [81, 19.26398604661127, 1.4201848910582278, 3.434401743614406, 0, 8100, 8, 6, 20, 0]
  - [82, 19.26398604661127, 2.4190005207080247, 4.03549808781243, 0, 8200, 7, 6, 20.01, 0.01]
  - [83, 19.26398604661127, 1.97489115210375, 4.206171853867029, 0, 8300, 8, 6, 20, 0]
  - [84, 19.26398604661127, 2.338215635938303, 4.294605979419238, 0, 8400, 9, 6, 20, 0]
  - [85, 19.751056950008955, 2.2954917464426337, 4.427743042265298, 0, 8502, 6, 6, 20, 0]
  - [86, 19.751056950008955, 2.6522058522388243, 4.384798161087941, 0, 8600, 7, 6, 20, 0]
  - [87, 19.751056950008955, 2.2009658486583845, 4.384904255560628, 0, 8700, 8, 6, 20, 0]
  - [88, 19.751056950008955, 2.3806182089683117, 4.357457535988655, 0, 8800, 6, 6, 20, 0]
  - [89, 19.751056950008955, 1.856727521033332, 3.874490185396796, 0, 8900, 6, 6, 20, 0]
  - [90, 19.751056950008955, 1.6102613250441815, 3.4028144226994916, 0, 9000, 6, 6, 20, 0]
  - [91, 19.751056950008955, 2.0395899052157187, 3.8307412556768012, 0, 9100, 5, 6, 20, 0]
  - [92, 19.751056950008955, 2.3683329317845603, 3.956127320865456, 0, 9200, 6, 6, 20, 0]
  - [93, 19.751056950008955, 2.394618315967751, 4.205100508806297, 0, 9300, 6, 6, 20, 0]
  - [94, 19.751056950008955, 2.857749847215598, 4.335096209245313, 0, 9400, 6, 6, 20, 0]
  - [95, 19.751056950008955, 2.958470182315462, 4.343158461463735, 0, 9500, 6, 6, 20, 0]
  - [96, 19.751056950008955, 2.2398452946167113, 3.977155314872467, 0, 9600, 10, 6, 20, 0]
  - [97, 19.751056950008955, 2.2586928316172497, 3.9509765279436304, 0, 9700, 9, 6, 20, 0]
  - [98, 19.751056950008955, 2.2419845743600435, 3.7392034381362262, 0, 9800, 8, 6, 20, 0]
  - [99, 19.751056950008955, 1.692756232918928, 3.5520580234693058, 0, 9900, 13, 6, 20, 0]
# checksum 99b365d4ffb3d923
