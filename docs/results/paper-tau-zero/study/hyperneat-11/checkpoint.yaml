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

rng: 217900303234828409 11368916450385578824 275528677878145766 111474825212250492 17139939666116341877 14383554741967605775 7253644096093358533 13374276240265596317 5009383241271079744 4324909010028202264 8517165155217376532 1378503362622873028 17390447726796083409 18047105110527801434 5725682124745033894 17888507124702016456 15842329988923496170 8138528552703106847 3564746629254757212 12595288950538209271 11382528345032762047 3626438285782299691 12474998375001570465 2973238724798244182 15702403688512932825 1520424904269076630 17263742795075108215 8880457254193890743 7732093437953254830 14793137053976942470 15777494577110345971 929213168104701530 17236627829602510531 15222386533917963570 5180206087889661677 13352491053737362690 14841580612263992584 9493097517558606418 1602996049424489967 12610814627074134320 5631477047574694103 6627593978401479078 2229212869674757206 12814899815419732508 12661149487572768568 10930052511449993324 7710881123587275561 1445051098105884185 16686348425275645030 16602773639483868087 8404804791182785130 6037897351962780350 16173459471473256134 2617539768838674209 2109289210844911201 15722380494093872377 126068793916664342 4084292743905474298 7455109129326560675 10536680022702857137 9212600977082320809 9043204766968822604 1990288716407070841 1192134595012141461 18022975316329405774 576288387928469464 17616089811322287653 3672019044688576806 7291644046230030666 4579838731170549049 12495892744423067290 6087739355823946995 2120308016913109136 17721092850579315315 13801509905975698596 8661285448788038608 11403009969113384285 14736616918078351967 4310548774903576718 16198327546676204712 9664196652239735966 13863966545626572834 4098619545631239581 1441446585388508031 12459989409842191094 10403873630642155358 14091837104704490143 2049418885327307370 6084495942838232111 6973646498601423417 14336481118577939307 12686954258081376001 18404562439439426354 3983784433640745876 16331894085201557623 11443941599495943387 2821450014484295067 3008504416498276779 2824697999468743673 11649017243954849704 14774268585388304869 477981029017473678 3860414814689808893 16738004069764075796 697305253601032463 1044740853993198571 2703319302008966138 9140742437912196069 3421355737677617280 18140590056690785691 17858941190836881464 10966965695015408968 17183032616744825323 11695946719700739021 17833067254568400271 2139815977215058393 7502269987310090650 10476300200227329119 3950347790840828209 15360262886333797654 8107229356222377558 4539583328243310773 718572982952201156 3586068554550407018 13090427023666542605 11727406532605308930 1928934035470262276 10627271154278897200 16922008912436487477 15755364010757937373 1792525682465665612 12297774656254387106 5653351786870644829 14925841575858596765 15048789680288088405 10673302970943389679 4244557100081259887 11894057618570468390 4247347275110264721 14729584139307204405 2330663170581488386 5162755811514005988 11925711201831142141 10901532664016865735 11192138911425889379 8739796575499673693 8643063771302252216 5345071371780687339 17451352849296297662 9669923224847856287 18026491835145391664 8189085202079603339 205969236290024102 16335683381777860541 7660050612847857032 9415804216956117206 7889501171863046210 5448559530030252892 6966639077885010357 5509512508451561198 7423884760233231886 8201026441739879702 8925425174810283781 4830130970444660255 1067327735694364864 18397815698600554455 16544504920882590772 16375068934716407511 16101704509059059039 17135817163269736938 10074319661875269384 13168660284280413271 3432151422858141332 15073397175508487265 17375703303686206156 520988944661666482 11254072160010593270 8355208354474693010 16924585339818617664 5364985341510959114 13558203061994132778 10556746817877990590 6458485069415904311 17188572031055478755 12774326605583557999 5572833674836779850 9961160627006712124 16142352738821440055 12134982047277756575 15745428749601569079 15583950570081724308 11692238189170235816 15583925086044871961 15497120774413333283 3956728764848312342 355220699715838360 10078920626251575666 5281681956906105452 1971348410563752756 4297249949131218404 14195796900667314579 12767973829915968877 17187581890956704262 13963513964452924712 11109847593844739594 11681290080988396680 3406827264397134558 15798972555428620313 10027584794813254479 14278637578361304952 11777941513791579998 11256708722801544475 12599399752158122905 17497656617934375896 4892989686545620042 854045207416504685 15343081494547747250 1573573383172794182 9339796471938029324 2900631486941966801 1084847289066598066 14468593938633081161 2179749687127919970 17321983088308126870 479006128981894888 237771346669540606 10315208641825625538 12205971916382780448 18415507394539616847 12199915776300313952 7692094045786861886 12763894692507849584 15862452309245293458 14023846036586210191 1136222277651358361 2373833956528103746 15353634219874543909 9969431115687698732 12558946257480992392 2339822548645943938 7281657238385473460 8520910754979970344 489753180863249442 6055786199794694797 2694315542082503698 15657284828359753808 11602188951685640540 6706850529184047135 14680611854426664875 8822021080266683222 13740223221641586628 17302014630040635247 10916914155784826021 2498448143598627478 3689352456660320618 17297046656314352792 7265693941059013642 17367235904477258855 11920033299754594223 15908705787794189654 13749679379586681305 17631418055866137611 10360999496579176296 17712473662861716777 15608093700625009294 11171863174561517623 1686874377132276450 15608573570460012128 6607966820094955241 13711947025454609347 1732732945700190417 5204108315995238187 17846814380704809751 4688372450629275322 12704868634369526053 6832319991663295074 8182496533375531624 9278743214201269809 2897785791319616363 14369121362390968081 7434996034658194733 5621675688900457808 14627245524970939140 1683438134224119592 6276994000001960568 9856082619445223328 14002217576518230936 3034696358211237683 8712611228667065821 14509816789726774876 4605826972143824976 12887415853674035338 17486377978880516018 18393718100564424751 8839574267759365824 17363321144197957146 11760964461940294093 14674439902208711200 16252399754814426112 17829688780770740578 18061540200819742146 12419907054851631119 2436695031515158524 827965951321059510 5031798597950979222 16136006081545402009 6274934188834496903 12359679337854112843 3688533449021499980 2471255935799698866 8489788939318359543 2045065802533371139 127
next_genome_id: 10100
next_species_id: 38
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [4, 11, 18], [7, 6, 11], [8, 5, 13], [9, 5, 15], [10, 6, 17], [11, 5, 19]]
  splits: [[0, 6, 10], [1, 5, 9], [2, 5, 8], [3, 6, 7], [4, 5, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.576560914721848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.14035930965432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1107871809212226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7755164243595116, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.535096096230057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.14035930965432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4693265334432124, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1107871809212226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.198406256684395, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.39711099686610246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2157688647024236, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23078041036644764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0496968792251202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.914723997312471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8064912071961898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5238805037746066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717358160493581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5279913627969021, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.547361647181589, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1743725739261236, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.135921916885317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8064912071961898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4068207306855367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3272053221567521, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0393842681710306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4948318996978811, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.005820627568513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6574386259551825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0666088408758885, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9371446606083835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4109146265652096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.35461384197822304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0496968792251202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8064912071961898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4068207306855367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717358160493581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16427505654586727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.914723997312471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38113223965436055, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5238805037746066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.8525882343692213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9543984481046404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.596366300801475, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.547361647181589, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.914723997312471, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5238805037746066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1726016823853853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.547361647181589, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5421612318665715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.29948052704441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1142068129578067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.194600474431527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8025270802177022, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7755164243595116, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23441272303283545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.29948052704441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1142068129578067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4486448351304777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.607747160284989, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7163269840463986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23441272303283545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2457955633605078, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.665697181784376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6574386259551825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8688108212326817, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.717873423684068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9543984481046404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5016658447386466, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4767032050230666, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23441272303283545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.29948052704441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1142068129578067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0305315906570274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.194600474431527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12457277339915729, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2315727120052955, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5290352543118684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.745280024944878, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.600681162824834, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9543984481046404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7755164243595116, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5421612318665715, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.345880779888723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2814694879750288, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1107871809212226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.865344294644014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7145264843215655, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.744557725159478, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46232266291617896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5238805037746066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9543984481046404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.111789266983764, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23078041036644764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0496968792251202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.542417024985016, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8064912071961898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4068207306855367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717358160493581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.2165825655751394, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27631815566291124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0496968792251202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8064912071961898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22632852434179773, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4068207306855367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717358160493581, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.576560914721848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.14035930965432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6912070372620133, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.86682363523173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.547361647181589, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.576560914721848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.261777302336143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7002004767417708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.287913146802899, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9318679035957602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7074746208009053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4517714633039492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7755164243595116, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.14035930965432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.178059189807786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.2866304619079143, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.547361647181589, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.665697181784376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6574386259551825, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.3408765957307263, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.0318558982316053, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9517935181883245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8559900502711758, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18513722188783555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3285521069180366, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6197644459549632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4068207306855367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.644035844858888, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23441272303283545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0496968792251202, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.29948052704441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8064912071961898, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9788438050091847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8569303075038088, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.150524406701638, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8114467969016403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.665697181784376, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4868879811293811, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.0507027300377154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.7886302930493954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3576451756258403, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7372220122566175, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23078041036644764, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.952504893546691, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9820740009405169, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4068207306855367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.028198929986852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.939301653617131, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23441272303283545, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.29948052704441, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.481119775192886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8550424910160608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.6748567817445075, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3792641238758607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.194600474431527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47528521633615417, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7755164243595116, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03291164251000406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.107759536629575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5161220077680517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6379455225380097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.075348036091484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5906300638213304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2042759406260397, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7546022147825775, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.822481510514714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.419084286832617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.794502041486695, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.137244413996799, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0807392507051783, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.859763600112987, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4510233677856097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4285492155460395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9092848464433776, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4940372570401999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7693766731834524, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03873921930514945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.995921123039794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8262622122936217, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7628106495510305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.895752902058313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1747855425593146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.027345265677213, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10177512718747425, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.107759536629575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8571279531419185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0245387139210833, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5161220077680517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.659279335735552, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.075348036091484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5906300638213304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.6535758069331363, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03873921930514945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.995921123039794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2732007485396764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5820680955781214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2754696146961004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7163269840463986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6054851229822185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.995921123039794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5820680955781214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8720757498713567, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31617478788604114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3362522573289124, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03291164251000406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5116753030554239, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.357246806065495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0865483955895257, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.625939686026155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5906300638213304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2042759406260397, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03873921930514945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.170288171656564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.326141605245059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13524906345360388, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5820680955781214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7163269840463986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03291164251000406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.107759536629575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.3946031065677356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.895752902058313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9827842346502638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.075348036091484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.67852674538444, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2042759406260397, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3612579643040436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8445804833639035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.797630127009316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3255356649701573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.198354911390405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2976122744888785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3798126890573, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.9020493234207665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.258158375717919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9330042304033523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1957570337806787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.502495063742426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1747855425593146, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.42145664063012, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03291164251000406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.107759536629575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5163230771697567, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.072961920927354, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6379455225380097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.075348036091484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5906300638213304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2042759406260397, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03291164251000406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6521764170144921, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6018897048548875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6769454888860045, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5161220077680517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.441215793371798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40783046398453077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03291164251000406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8445804833639035, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5161220077680517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.075348036091484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1819649542878298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.954306332907605, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03873921930514945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0707530760594763, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.995921123039794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5820680955781214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.302260253311345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7163269840463986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7139961552220693, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.03873921930514945, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9974911905472994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6806998065755916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80149616306894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7163269840463986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2042759406260397, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6054851229822185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.01627743517930691, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5581321023518426, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.895752902058313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.690194785331646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08002114282473904, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3362522573289124, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3018040693311037, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.089207793228825, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5820680955781214, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.895752902058313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.467769062439584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.772122616972155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.09816626121543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3362522573289124, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8398414060033639, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.107759536629575, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.258158375717919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.589132657432117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5161220077680517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6379455225380097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.502495063742426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026684785737592868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.42145664063012, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3856022971320496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.205820880630767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.769195243386371, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7147075287862108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0795165258513768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.114727650283794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1957570337806787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.502495063742426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7961103356464757, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.42145664063012, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4626726429466982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6054851229822185, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.65231336387466, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.895752902058313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8047742087916427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.3973629128394793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31617478788604114, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.405289052347044, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2481878848590666, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.8833017581323075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0304835664108245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.4316467189545814, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.476276662091315, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8995856684029062, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3856022971320496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4589636822490277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.345198608310417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6018897048548875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.2280648080434364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9330042304033523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1957570337806787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.198354911390405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.42145664063012, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4626726429466982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.132598478327744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 8, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.258158375717919, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0795165258513768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9330042304033523, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9462921763777357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.03484676376671669, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.626350918632884, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.657836320160408, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.419084286832617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0704315951009646, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.291679191730745, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.785986707858332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4940372570401999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698771882950541, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.26373507173499733, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.822481510514714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 5.405567768171244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.484316513404345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.551278503702673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3923241472326082, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8893314622044781, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.4293145759665697, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4940372570401999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698771882950541, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9702685339947732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3453994353600764, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 7.690886241696047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6018897048548875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1469331283604332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6734712064462984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9787898647543223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.813771170511463, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40783046398453077, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6693779051389406, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5668044284326883, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24965828921581848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.422080181798206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.495347498602012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.034870679445075714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1927201711454904, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20343709038432156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14603837577140671, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4475167513903783, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5986330151726525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0237671401900719, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9336814793296948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1385689914925, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.656391133826877, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26513364197463785, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4692867382439556, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4125099412421105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3947718720644642, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.5585633232980887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6063923548193948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.564970471983565, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.27460797003772663, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.612774772071229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7929721504588726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11226031584717833, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7062539438135202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23847417849334046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.149849457976188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7283218710069552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.002256013445694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18556115796615383, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1425682995326924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.008396621722368436, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22539640224028362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09516443341796066, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.49567844735367017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7176232870334154, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23263526876853352, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2513953987645317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15702412638333865, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.094565664594002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01798227238010086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7370914271166342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8578562715521585, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.12578446159077927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6070537694117218, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5187414561158694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.575436245060751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31293500748438047, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.026759800563203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.584767740861481, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.255222081137087, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.5932949725532395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6913781623111543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6570319839498782, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29218902490476795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3430733854954717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6922920465461936, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.219795525136785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3273836011757136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46526188911347033, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6842144358845959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6794727268590722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2638045339959436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0033848483880834, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1837549147248383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8781681589997974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9042878704070343, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.278638690180268, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.252425512853806, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9849109805075908, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.8932433991514235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.902234219736151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0604549306205397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6696358991142506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.01893491860808, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.026112489636618275, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7070428965978508, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.698259491531686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6714120034510604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0713323165998183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7284290830070483, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.871073024394466, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8832232910559499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.310892901186729, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.78500697638066, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14186697526653846, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.22993073233637223, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9282392845631153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0265252584378872, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1531442618855613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.406238947800876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9051360194061282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.9054512469215394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.868642362196749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3708504122091676, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4618203284424774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.375764122088659, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6328649775854027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0745467375076347, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.971495288200523, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6209807457345405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5401453754120937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7085577286695264, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0770454671453578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.958560635076848, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9726886409873428, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.25921497949384525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6919706847088638, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.726714279383091, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2793175690128895, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5015014308883092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.178014741120421, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8324505019458266, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.94427838611506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.368750868181761, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9088062733231043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8415804989256732, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3909441080259737, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3592511437822319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.959769905483931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2023693552839374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.008601554304955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28260251650348, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2098235896092289, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5025999820378106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.69785000148708, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.017302848141930505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.16469714168950889, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7354565992882303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15790208141211953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41069782809051136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.968296585843591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.352671337397152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49884880451633345, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6209374831350478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4484843600348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.1346832470769472, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.269715424690799, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4783901715577179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44717965242663954, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0874727968183042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8242117433840767, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5864376740832562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10067, 10073, 10091]
    representative:
      id: 9950
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.5835124869309244, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2569826254938103, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.665697181784376, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.6026814826926332, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4155735581897642, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.0507027300377154, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.443817293840054, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.9543984481046404, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.184568831558991, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.547361647181589, enabled: true}
  - id: 37
    best_fitness: 10
    last_improved: 99
    created: 99
    members: [10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10068, 10069, 10070, 10071, 10072, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9913
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4430702598959089, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.8939789912420208, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.08929690143887548, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9765140468470535, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.35400428173148, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8023432898676235, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.8845018221560835, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.6796889297144593, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.419489248777384, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4502101678212901, enabled: true}
champion:
  fitness: 10
  generation: 4
  genome:
    id: 486
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39150461198365466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03147790443080489, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.190971193847958, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4129621743466684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9653968368409522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37774712277746114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7882326497771326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36619259133046, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.152391825979491, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18866619387230932, enabled: true}
history:
  - [0, 1.3537014474453572e-27, 1.3537014474453573e-29, 1.3469159338011757e-28, 0, 59, 1, 6, 10, 0]
  - [1, 5.044466217030948, 0.08630984563591702, 0.6129014139289763, 0, 171, 1, 6, 10, 0]
  - [2, 8.375803246125079, 0.2803675830220639, 1.0836837275142877, 0, 285, 1, 6, 10, 0]
  - [3, 8.427146458830224, 0.633863833355273, 1.7777806014585114, 0, 367, 1, 6, 10, 0]
  - [4, 10, 1.2732252644503017, 2.067046758380429, 0, 486, 1, 6, 10, 0]
  - [5, 10, 1.588958069391679, 2.3069689849589796, 0, 500, 1, 6, 10, 0]
  - [6, 10, 1.6932516185089839, 2.303506876495741, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.9235767656032536, 2.6793604461859135, 0, 700, 2, 6, 10, 0]
  - [8, 10, 1.9908939426693741, 2.4984982034054712, 0, 800, 1, 6, 10, 0]
  - [9, 10, 1.9432438523033275, 2.6333449530389474, 0, 900, 1, 6, 10, 0]
  - [10, 10, 2.1513109636469423, 2.5324887063575456, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 2.398283473143925, 2.6079978966924013, 0, 1100, 1, 6, 10.01, 0.01]
  - [12, 10, 2.74579543148531, 2.9261491436468754, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 2.622768393137651, 2.7938374924644687, 0, 1300, 1, 6, 10.01, 0.01]
  - [14, 10, 2.9861352323834223, 3.124853956185438, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 10, 2.4122893493413486, 2.7724183644413247, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 2.3767416766836873, 2.7813454515399254, 0, 1600, 2, 6, 10, 0]
  - [17, 10, 2.340722984671172, 2.9338412744262303, 0, 1700, 2, 6, 10, 0]
  - [18, 10, 1.6147546876599583, 2.185561431876058, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 1.8985117305610033, 2.4521266219116105, 0, 1900, 2, 6, 10, 0]
  - [20, 10, 2.2283130001332765, 2.8930059136362765, 0, 2000, 3, 6, 10, 0]
  - [21, 10, 2.435702466090728, 2.617756422416873, 0, 2100, 4, 6, 10, 0]
  - [22, 10, 2.134185027384648, 2.49033028136884, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 2.1289741107850495, 2.7049248629998828, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 1.675072871948357, 2.1161249027735973, 0, 2400, 2, 6, 10.01, 0.01]
  - [25, 10, 1.4561804334897934, 2.0321531081133233, 0, 2500, 2, 6, 10, 0]
  - [26, 10, 1.8089700472946815, 2.1522998266818645, 0, 2600, 2, 6, 10, 0]
  - [27, 10, 1.9587696119514848, 2.2793973150168876, 0, 2700, 2, 6, 10.01, 0.01]
  - [28, 10, 2.0429669829762473, 2.3631169819415883, 0, 2800, 3, 6, 9.96, 0.02]
  - [29, 10, 2.5913261216923753, 2.662466403878153, 0, 2900, 3, 6, 10, 0]
  - [30, 10, 2.890886511208261, 3.1739718748645442, 0, 3000, 2, 6, 10, 0]
  - [31, 10, 1.784916860903089, 2.6107194942722787, 0, 3100, 2, 6, 10, 0]
  - [32, 10, 2.440781774931281, 2.655252370078114, 0, 3200, 3, 6, 10, 0]
  - [33, 10, 2.948457074719366, 3.044038353381534, 0, 3300, 2, 6, 10, 0]
  - [34, 10, 2.372813888686361, 2.530680577060663, 0, 3400, 3, 6, 10.01, 0.01]
  - [35, 10, 2.7688862012032165, 2.793567118125304, 0, 3523, 3, 6, 10, 0]
  - [36, 10, 2.607300647005476, 3.013301554516118, 0, 3633, 2, 6, 10, 0]
  - [37, 10, 2.4179782874463367, 2.8357350507040104, 0, 3700, 1, 6, 10, 0]
  - [38, 10, 2.3390924540727065, 2.647596667578486, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 2.4223721296696903, 2.954596912253438, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 2.2130524641084284, 2.8887601675318706, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 2.620897361119576, 3.18747099398162, 0, 4100, 1, 6, 10.01, 0.01]
  - [42, 10, 2.728296712055523, 3.4062495630816723, 0, 4200, 1, 6, 10.01, 0.04]
  - [43, 10, 2.416495863638322, 2.9191138172483737, 0, 4300, 1, 6, 9.82, 0.01]
  - [44, 10, 2.5041108760520525, 3.1073801432908406, 0, 4400, 1, 6, 9.78, 0]
  - [45, 10, 2.3990826281564925, 2.9283015957897316, 0, 4500, 1, 6, 9.77, 0]
  - [46, 10, 2.5661443610409957, 2.9223167139055164, 0, 4600, 1, 6, 9.71, 0]
  - [47, 10, 2.623743592019588, 3.0837046673868937, 0, 4700, 1, 6, 9.5, 0]
  - [48, 10, 2.011167591023977, 2.4423344462638426, 0, 4800, 1, 6, 9.53, 0]
  - [49, 10, 1.7439114581869766, 2.460892258464987, 0, 4900, 1, 6, 9.72, 0.01]
  - [50, 10, 2.653236515378215, 2.9183483065928466, 0, 5000, 2, 6, 9.73, 0]
  - [51, 10, 2.490389337805065, 2.9594674001412966, 0, 5100, 1, 6, 9.82, 0]
  - [52, 10, 2.874554717103054, 2.8873289896635224, 0, 5200, 1, 6, 9.91, 0.01]
  - [53, 10, 2.31627864782669, 2.8351583434489425, 0, 5300, 1, 6, 9.8, 0]
  - [54, 10, 2.1105413504697954, 2.4068464692108855, 0, 5400, 2, 6, 9.94, 0]
  - [55, 10, 2.3576320294975996, 2.5772769376341116, 0, 5500, 2, 6, 9.92, 0]
  - [56, 10, 2.5687026147719894, 2.7961298137121644, 0, 5600, 2, 6, 9.97, 0]
  - [57, 10, 2.475903888155327, 2.8506949952127236, 0, 5700, 3, 6, 10, 0]
  - [58, 10, 3.301919099289301, 3.2163895979744583, 0, 5800, 4, 6, 10.01, 0.01]
  - [59, 10, 2.5920418366023976, 3.0231416063673073, 0, 5900, 4, 6, 10, 0]
  - [60, 10, 2.7856190413268616, 2.9650974521814155, 0, 6000, 3, 6, 10, 0]
  - [61, 10, 2.8324941707122964, 3.0541911154785524, 0, 6100, 3, 6, 10, 0]
  - [62, 10, 3.216119533081482, 3.4473883881941023, 0, 6200, 3, 6, 10.01, 0.01]
  - [63, 10, 3.108726909127751, 3.35254967067847, 0, 6300, 4, 6, 10, 0]
  - [64, 10, 2.6027195091173088, 3.28550892907768, 0, 6400, 2, 6, 10, 0]
  - [65, 10, 2.5227526409510945, 3.0986187158510448, 0, 6500, 3, 6, 10, 0]
  - [66, 10, 3.371569389491918, 3.180212789376146, 0, 6600, 3, 6, 10, 0]
  - [67, 10, 2.468026399028454, 3.081395256812, 0, 6700, 2, 6, 10, 0]
  - [68, 10, 3.462325166900949, 3.65309683817836, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 3.4491652354041973, 3.773868306975267, 0, 6900, 2, 6, 10.01, 0.01]
  - [70, 10, 3.1189078105067365, 3.2185670212012334, 0, 7000, 3, 6, 10, 0]
  - [71, 10, 1.8999254182699334, 2.8713922319692187, 0, 7100, 3, 6, 10, 0]
  - [72, 10, 2.488204546604404, 3.055189585391426, 0, 7200, 4, 6, 10, 0]
  - [73, 10, 3.284974950911597, 3.093006125473992, 0, 7300, 3, 6, 10, 0]
  - [74, 10, 2.90776187202473, 3.4897738138208725, 0, 7400, 3, 6, 10, 0]
  - [75, 10, 3.084316813349368, 3.7926689960232776, 0, 7500, 3, 6, 10, 0]
  - [76, 10, 2.7380530703448147, 3.8802422409337787, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 3.5262975829245744, 3.962677416137874, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 3.1337368359279396, 3.8932698025215653, 0, 7800, 2, 6, 10, 0]
  - [79, 10, 3.2266670457253457, 3.6017604822709117, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 2.7692899183149997, 3.5195634935415523, 0, 8000, 2, 6, 10, 0]
  - [81, 10, 4.296443149522698, 3.7840165465482385, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 3.921756376411923, 3.8408161586980625, 0, 8200, 2, 6, 10, 0]
  - [83, 10, 2.943355906927086, 3.643271457050919, 0, 8300, 2, 6, 10, 0]
  - [84, 10, 3.387694856105527, 3.6307946504022874, 0, 8400, 2, 6, 10, 0]
  - [85, 10, 2.7168219854535356, 3.4775918099130023, 0, 8500, 2, 6, 10, 0]
  - [86, 10, 3.001374867821591, 3.6022003571322143, 0, 8600, 2, 6, 10, 0]
  - [87, 10, 3.1324286582040117, 3.453523369403428, 0, 8700, 2, 6, 10, 0]
  - [88, 10, 3.2705945407947583, 3.6461857350965565, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 4.191662241204337, 4.269734774378899, 0, 8900, 2, 6, 10, 0]
  - [90, 10, 4.745543257741848, 4.269624649734173, 0, 9000, 3, 6, 10, 0]
  - [91, 10, 4.299195453712835, 3.9905377865828338, 0, 9100, 3, 6, 10, 0]
  - [92, 10, 3.8517234255679638, 4.003903233726795, 0, 9200, 4, 6, 10, 0]
  - [93, 10, 3.576010548573381, 3.769594330621441, 0, 9300, 4, 6, 10, 0]
  - [94, 10, 4.078972908154625, 4.0357559211929095, 0, 9400, 4, 6, 10, 0]
  - [95, 10, 3.8263677510795016, 4.153819917607529, 0, 9500, 3, 6, 10, 0]
  - [96, 10, 3.808431697549999, 4.205477690511504, 0, 9600, 2, 6, 10, 0]
  - [97, 10, 5.261062096471046, 4.4027231804330365, 0, 9700, 4, 6, 10, 0]
  - [98, 10, 2.9173004575012835, 3.899430110054204, 0, 9800, 2, 6, 10, 0]
  - [99, 10, 4.6461978878235595, 4.527252729326284, 0, 9900, 4, 6, 10, 0]
# checksum fnv1a64 717efdfb18658de3
