taugait_checkpoint: 1
generation: 39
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

rng: 17676816175085932566 17147466233977120729 541622308419704746 7687440919070211007 3756574043678140222 16939545817264049254 4287118231402825787 12789164338236832455 17092233320729638172 15075448208538604973 333802164660575072 7294515986931108404 8154545297699836936 13472549369162200357 8623879359920006744 18049216284887365307 4252462621042570797 13991720490528921512 1620453905708821849 16407127619683284625 951679078984894001 15796897188519486618 14581241535896260766 18214073782280346190 13357965183560785364 11891066085911490414 900414839653780712 8895256699896520296 845828746454903636 663113898135227233 9887079892145369432 17648760559695919627 11221875647342144947 12930419213713397067 3990772844739477705 2784650187498006634 8368356956705079731 6333250212052725103 16605235836559578429 16370240796275819503 8881155042234108343 18196811033495769236 15890405781428279717 2492883248941395147 14942964811378172955 14987683453903122361 17875674505931344071 2043700280480721436 1958074161643021147 15039920646135522494 1185885644212946689 12045600685534290022 17036939940531872738 5108117826428289655 15917320193983601835 5399875327563312053 7006800683593316757 7896020242957762253 13139005227988498366 16105779036149877939 7556161293730908392 9134056303354119772 7139082108799396560 8006312749316116024 9341730952850639171 16924792204082863639 5472201979407151248 6914582786506848641 5110931116543511371 6084285810319658304 13038077051327970129 14855079964724002769 12525391602633016238 9844007778943090203 9049065151566099519 10766058515229950928 6006841775728920373 14276663275050882550 13102790094180232936 15182071652248095515 2534029584859633967 15952631806165297615 4130778353703660188 6591182290177453086 13148905842555950769 4904848692865389701 5118546869939618633 8548207254149797107 3100167158962184454 12757864815821896707 10787749593752741822 4182996326154188797 565745009309629498 1498905539238217656 6696365911827200300 5153954621573154268 15623026969197718231 4451129529587575135 11475927637090239093 17353539303135085283 15008919955398150935 16944906196235568235 608850428536382810 17726410527294616362 9082322451247177755 19481593390583348 10552570141421653965 11501706216255464908 17852886316081688665 15423440211802391526 11399788909666725764 5479446835819697606 1923076993259594556 13860680143269707009 5694544396146144182 11829228132316060893 11976160508773760356 17718601323790661201 16927199196729565365 15039599164489686841 12578474159550535353 1605615533320337198 2700417807081831802 1968879677826087226 16652961268991004110 260022811098496439 17009384439022754719 12163899822487259664 15762696003563123433 4443998137828347162 11839146720271756555 7599202573044105813 994818393005112121 12766420129623397320 7251512184795582653 16395695106251761266 13071359462560932971 6178240242691852753 16229728900058509816 13473089811235320205 3796596195233631735 17709022944286013485 6596851305622041873 17379393112517466950 12056539629143590900 14754548748305266138 9687815945506028524 8919892177005398075 2493207482147117944 5371579063642910445 5874954543118147309 14487870355678442602 11201734106382059468 12171498296512189797 1096092003709271331 10188599285759425468 3419100964854427020 10709100038897658329 5543752781445999346 1282102987654731391 16580241454227121631 7564248152702940046 5258775872736121527 6654743227648396627 10328555258821305426 2473211258752525242 14142350605711618144 415294870821904252 16480440430601674035 18110452529688705296 8396299150198385308 3822257362390487466 8551051338839268621 8229286944741989731 16054386648297108255 16745766838824352715 4489873367114905722 10942217556349928688 632548623159481962 16472753608129482048 6906160821794037687 3199779661095408815 14614567880020797307 9557937575096667435 4782273906088219175 14145413179910285051 5342143471346901552 8584729385675249330 15938253358365667866 389223015877946302 16085727909262306377 4018979305507445932 11356705115833057924 17034797505232752099 14768483082167664393 3747298286200492443 3600937469607453318 8495591884386083746 5727635464533057308 94827351783702781 16132559958099513209 6425246911352498783 3040382237012743450 11835512780247900267 9979514489590154441 9893049738715169234 14064233640082564246 309642314795914380 15773891737992775328 4246863158072299153 12423328214129581807 15314647478750454276 13547244543652150652 6547775406099547934 611745563636164546 12961389100160525931 3597211302485300350 7101874819642271980 15270466835115122101 6573171130668990521 3319458920115284313 12402978068806374405 4361868371832881689 1592644129772641123 8425232955891931971 12473701267911924803 11112338983052652875 5351811711390020416 6894324268856733043 15894529024816908818 10303985991017177137 16731674940008100786 12149776413282997019 382643373853795355 9021067289135255407 3294799073351638578 8896334678716171623 14411404561845379875 3038483675260026086 8146916463719378216 1156760937647129714 158098250359190564 9958298378677918511 17549892302604786337 9877418900735450175 10557177361780705992 1118357541640461160 4015493484656823028 3432304324088324535 9794966022897355716 121562565200778580 3673115093484630037 12906777249569598486 1022437502011668337 16424940255678953776 16479737027579223955 9091624205066402453 1782470740159939650 14450545718891820937 18103538457023210742 14781489628629568044 15051590855142250108 8873352076347504392 9904644783062160466 3164778635273696390 13866831568143364740 17033824771155961712 9300931209294937612 1363906910981933131 5756230388631939115 2383957410386136462 11536999484034664645 8462183778515731437 14518985127766746379 15670485498270809317 9724138116365821474 14708577658049433750 3264790346660398952 15310491075778173269 8238701918309689041 14315302710551775997 10696826205404274557 14693442162268593855 17783130708444744335 8099458780997980909 18028884588492046161 10316745125690374843 4372830559869335232 10425590944517634137 16156528077987516669 3253079172365705618 13083844905636592859 1590409862537722941 8455053317868596922 8636209264866950045 1271541261855116962 2725455403221186080 7025040070883983825 8632693076049351650 3611926084843956561 9494589826894484723 9110266704427500067 10754166058114806477 17695634218698257567 4701911279810663070 11691259015382418133 17126748837870821263 14904214668346120514 11824336356932253715 8671839931886701918 17118139204714513047 16846780908962649015 32
next_genome_id: 4000
next_species_id: 8
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 9, 14], [1, 5, 1], [1, 6, 6], [1, 8, 12], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 11, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19]]
  splits: [[0, 6, 9], [1, 5, 10], [1, 6, 8], [2, 5, 11], [3, 6, 7]]
genomes:
  - id: 3900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 3901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523293907430898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6981877323619576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5120507544427231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3764612793511725, enabled: true}
  - id: 3902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9845433627887785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9100548118772964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6445244328782627, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6233991144865855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.672981962196382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3676052159086539, enabled: true}
  - id: 3903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7371700490386123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6550520603435679, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6042181374251223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1385338171030766, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8815199182677775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3410324193628476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0106481702375594, enabled: true}
  - id: 3904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3679280335193296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0010955572051117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5548394333742015, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3823134492110842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.008842461458612977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5485605105424776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0155629424946206, enabled: true}
  - id: 3905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.571313133498175, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5534491410468283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.17858192400675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.855917949219358, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5332399065892929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.835946985643556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6059444752623961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.420464354542443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9705676991734822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2770560488440366, enabled: true}
  - id: 3907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7574579369962156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9676553943172856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5938277920100304, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6985566853676954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.916855587030456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 3908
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
      - {innovation: 0, source: 0, target: 5, weight: -4.120228998398106, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.288745975729889, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9577218537300682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.793438769700389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5876373496887328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3983054134979298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.298355641768832, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9764519025671633, enabled: true}
  - id: 3909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.443295309167397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5239309466650499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08983820446718271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3898280441057027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2760201273116079, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1197395847860279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.916855587030456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 3910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.049022446366714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0010955572051117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5164653157381445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5820432620381624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7424646790528748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6659393996541256, enabled: true}
  - id: 3911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8601878991256853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.173295634962702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3407599179370449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.13576516805196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8485611399044255, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2595971393694323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1454373405537868, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9378670418318903, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.9508364011010046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.681440791473916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.25922397270914344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7756294573563551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04532434198870358, enabled: true}
  - id: 3913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.022384954209805574, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9577218537300682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 3914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8601878991256853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.23615074678158815, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.13576516805196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.950617197669313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18477095288694212, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2595971393694323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32130298526148837, enabled: true}
  - id: 3915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19636425613871133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.767136024257487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159805343305918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8624845154816917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5127451272204417, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1891933309467613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5531122354058977, enabled: true}
  - id: 3916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.363683217734663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11259180411934269, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9795304350639272, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2496582759867676, enabled: true}
  - id: 3917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.566479238357435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3092021861862625, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7510407102338654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.004283661020209, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.836592027718856, enabled: true}
  - id: 3918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19636425613871133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5688576005877213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.363683217734663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.210795472188721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04396212968176147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09416088998808822, enabled: true}
  - id: 3919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7443106657000211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.304758764212906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2829146589833789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7424646790528748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9952259483085731, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7804325557808607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 3920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9278561583513059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.604058099319586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.793438769700389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6775708885478195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18481336339510826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.15250404278792, enabled: true}
  - id: 3921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08983820446718271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0617437000808092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18786261609132304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.916855587030456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3922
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
      - {innovation: 0, source: 0, target: 5, weight: -2.3679280335193296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5130391829519136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9154648068022575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32759853907803504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9133054238682194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3823134492110842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1731581688056898, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3410324193628476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7271405346543809, enabled: true}
  - id: 3923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.049022446366714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0010955572051117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8940240835707328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7444935040939267, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.009489335881964767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0578677399733243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3926339896448694, enabled: true}
  - id: 3924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9845433627887785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.815422498578525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2349133653874364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4189428063077012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.793438769700389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4713768270340148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7459294685878497, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.672981962196382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.292802909381649, enabled: true}
  - id: 3925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.538862360643744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0600315418054187, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7424646790528748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 3926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6059444752623961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.793438769700389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3823134492110842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3593575942800985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7688115308876013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9764519025671633, enabled: true}
  - id: 3927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8601878991256853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4843156456040587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9154648068022575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.13576516805196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.950617197669313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.757068948654656, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8210632745825386, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5485605105424776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0155629424946206, enabled: true}
  - id: 3928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0816648768859403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.64993571181377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2894112876231845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.8375049356748998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2869288768274285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7804325557808607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8755671302927045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1252625223133235, enabled: true}
  - id: 3929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4884702882097294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6059444752623961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.681440791473916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5774844851437568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18490700564266438, enabled: true}
  - id: 3930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14651777540760214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6059444752623961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.001882610153858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0032573979590236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.681440791473916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.807813938870686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7271638073307651, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0071349548394464, enabled: true}
  - id: 3931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0442376441111745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3991114110783522, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3604212841095397, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5820432620381624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.570711541037638, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6251617428569051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3735623142602686, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9764519025671633, enabled: true}
  - id: 3932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6059444752623961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0323976267662585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7756294573563551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2632012206172203, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18490700564266438, enabled: true}
  - id: 3933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.443295309167397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 3934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.39676995707272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0010955572051117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5602360659310579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5332399065892929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6483918623002864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.290095091725214, enabled: true}
  - id: 3935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.049022446366714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0010955572051117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5602360659310579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.146043310545402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7424646790528748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 3936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9676553943172856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11895609774010552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.43422538624403084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1178988976458961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4035608701112594, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 3937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.887367820021976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9278561583513059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7510407102338654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.419144386765838, enabled: true}
  - id: 3938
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
      - {innovation: 0, source: 0, target: 5, weight: -2.6496611921737196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5484642076570718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9772377165840602, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07249024426515671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3593575942800985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7636280632854033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24334600696350195, enabled: true}
  - id: 3939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3679280335193296, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.136899786453169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9154648068022575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3823134492110842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23776130924800828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0155629424946206, enabled: true}
  - id: 3940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.363683217734663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3325796615406888, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2496582759867676, enabled: true}
  - id: 3941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03336596563041594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9056318283303149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07751248709871811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159805343305918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.468677073415292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8022105248775409, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19850984461662907, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8662651767828651, enabled: true}
  - id: 3942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1333187058202823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.767136024257487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1270550529899777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8624845154816917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6583136861421572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6758837108124292, enabled: true}
  - id: 3943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.840161221658323, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19636425613871133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.767136024257487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2869288768274285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7804325557808607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3868730921673162, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5531122354058977, enabled: true}
  - id: 3944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9040717245343473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7393541593255208, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7995734188615435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9577218537300682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.950617197669313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3387462732881845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.55498454656708, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3983054134979298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093201327070096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4357247180208965, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.249488280790847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3135473720938338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2869288768274285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3743930610441837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5061043613630263, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029135612946439, enabled: true}
  - id: 3946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8248231006250093, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3893076740198773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0442376441111745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629052708596059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6058638230681517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0496134575259215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4192860039700403, enabled: true}
  - id: 3948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07813847676601013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9577151419665348, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.681440791473916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9433047619910087, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11153643117249312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5494309132356746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.637249865123294, enabled: true}
  - id: 3949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.730466548927586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.010270188985798914, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3274522306104157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.5820432620381624, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.681440791473916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.807813938870686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9764519025671633, enabled: true}
  - id: 3950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45369096876790804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07751248709871811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.716533764464844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8022105248775409, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7917619960046927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029135612946439, enabled: true}
  - id: 3951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.331778696389893, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9764519025671633, enabled: true}
  - id: 3952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.420464354542443, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9705676991734822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4472580069581791, enabled: true}
  - id: 3953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8601878991256853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9039401086351897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.13576516805196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9965651223000291, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2595971393694323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9577218537300682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3983054134979298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093201327070096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19636425613871133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.767136024257487, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159805343305918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10603906479746183, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22108673563363773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5531122354058977, enabled: true}
  - id: 3956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9577218537300682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3983054134979298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0988413556255345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0635526696449689, enabled: true}
  - id: 3957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.137528526075257, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9278561583513059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7510407102338654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.807813938870686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7357663147978434, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9278561583513059, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1413431374836969, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7510407102338654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1190940034255927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2852422414311859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08983820446718271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1270550529899777, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7627893139805533, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5004635066815573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1197395847860279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.42847717948018604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 3960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9818933490475854, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6059444752623961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0081434541976817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3823134492110842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561811118039391, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9705676991734822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.090784752898767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22759902261216985, enabled: true}
  - id: 3961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.498120120075129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6870019089200806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.468677073415292, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7400203589618399, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4257132592358035, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03128387910420116, enabled: true}
  - id: 3962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2869288768274285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7804325557808607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8755671302927045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029135612946439, enabled: true}
  - id: 3963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.159290874504931, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3792056857632894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629052708596059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4189428063077012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.793438769700389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18481336339510826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7804325557808607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.672981962196382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029135612946439, enabled: true}
  - id: 3964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.049022446366714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0729935876932397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9154648068022575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3823134492110842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9722159165943718, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0155629424946206, enabled: true}
  - id: 3965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629052708596059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0068567159563584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.2971974518303773, enabled: true}
  - id: 3966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6964058346965816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8031187186086639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7504292981045393, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5332399065892929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.591126145926897, enabled: true}
  - id: 3967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5893279340352064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6954222652778832, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9879797535290922, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3494767402873424, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.811599886463338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.681440791473916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.27553000562009766, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36243564766704583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4896417241450295, enabled: true}
  - id: 3968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.6330523185618127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08983820446718271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1257609524053718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8851301044294737, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18786261609132304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.916855587030456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31827296181086884, enabled: true}
  - id: 3969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.049022446366714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0010955572051117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5602360659310579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.363683217734663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23776130924800828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2496582759867676, enabled: true}
  - id: 3970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42185501676121945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.386533357641314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.681440791473916, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7119365341095472, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18786261609132304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0680197953977681, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.540337794323251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9696628757544026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3135473720938338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2869288768274285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.807813938870686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1354604564812285, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8755671302927045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.029135612946439, enabled: true}
  - id: 3972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.964527814212067, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9676553943172856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629052708596059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7510407102338654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.455359540531584, enabled: true}
  - id: 3973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2121831791377513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.48347928424596964, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.096999671538995, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.428746995038579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2595971393694323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4687348666365563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07813847676601013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9577218537300682, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4713512044767465, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26803574169037986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093201327070096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.621995458398413, enabled: true}
  - id: 3975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8478013243560625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9056318283303149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5602360659310579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7424646790528748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8723076133921033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.006849349072597, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 3976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.950617197669313, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3475485865977015, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8787175846644493, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5332399065892929, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8770012608739433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07813847676601013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2952277260411753, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.887913648457332, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3355642218008268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7790132573418073, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6698497891064064, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43376501617556806, enabled: true}
  - id: 3978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3336161960075137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5602360659310579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159805343305918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8624845154816917, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9294192509692627, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.48439097614263793, enabled: true}
  - id: 3979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6719261966654306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.13576516805196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02997736371569726, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21015464710388498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3648080659899675, enabled: true}
  - id: 3980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0874561722889378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.48374268375282664, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.015066372471583, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4536018671681998, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.159662953819645, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.180769337388905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8093201327070096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4821765757239989, enabled: true}
  - id: 3981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.690187101228168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.136899786453169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9154648068022575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.183881248290918, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.457241535582098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3823134492110842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8584635315798765, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23776130924800828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5485605105424776, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.122861632640417, enabled: true}
  - id: 3982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6872916761032315, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.1975943563894655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1375000056873334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23776130924800828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2496582759867676, enabled: true}
  - id: 3983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.3315657734111195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9056318283303149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2829146589833789, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5923869515291713, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4066451361488717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7804325557808607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9096537632791258, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.049022446366714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0010955572051117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5602360659310579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9831011655525337, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7424646790528748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.316350737720093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 3985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.2967697674960705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7160386932924909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08983820446718271, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.07408840889311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.9549507878276422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.536068530854328, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18786261609132304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2431547916513268, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.815422498578525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7891589472690539, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4189428063077012, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.793438769700389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6336642473224394, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18481336339510826, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23862438080164267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.916855587030456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9370795364851343, enabled: true}
  - id: 3987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.920268769170335, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9676553943172856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629052708596059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6222729577798611, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.611587220820474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6985566853676954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3618727592082443, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9159301586323703, enabled: true}
  - id: 3988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4727189600210284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4982859540681237, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3396582998412248, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.5287222621005028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1197395847860279, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5830140941187801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
  - id: 3989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9056318283303149, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07751248709871811, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.525732712176058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.363683217734663, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05882821269071603, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23731025373061498, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.069627622973688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2496582759867676, enabled: true}
  - id: 3990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.19861174528464276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37831121677968343, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2869288768274285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7347153182640048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.23776130924800828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8755671302927045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40247889322146013, enabled: true}
  - id: 3991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7829578299190378, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3000014106940517, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5716847948315058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.8292501095459022, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4881613832680224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18786261609132304, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.916855587030456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4771411938786655, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3271879024096278, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7510407102338654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12620791596626801, enabled: true}
  - id: 3993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.049022446366714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0010955572051117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21952805077057724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7347848396607386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6319976954566604, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7424646790528748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.49389065772188245, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5914113532910161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9805654812322744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.154285300697065, enabled: true}
  - id: 3994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.0345321897974706, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.136899786453169, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6952356032191324, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0081434541976817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.650093561162798, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.3955099370233603, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8285580349254211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1056670238518675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07813847676601013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.6483606884872164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9381241923721576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7337957607443202, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.10785138208999745, enabled: true}
  - id: 3996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2468177103873113, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7840659818366593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.6042181374251223, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.059952114043512, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3608396498217248, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3983054134979298, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3410324193628476, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9834367090813088, enabled: true}
  - id: 3997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.454524424526082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4077854181286247, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6059444752623961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4740955283782016, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4640102410514455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.239110824571632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.807813938870686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7756294573563551, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18490700564266438, enabled: true}
  - id: 3998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.030491678043856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.35846990067474604, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1301809314662883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.04156996030069, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7510407102338654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270452016078779, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1987352422253474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
  - id: 3999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8601878991256853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.200517546562004, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6127235897833221, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.215220601211747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7190401107754045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2595971393694323, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5907617149182556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0545279925149003, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 9
    created: 0
    members: [3900, 3901, 3902, 3903, 3904, 3905, 3906, 3907, 3908, 3909, 3910, 3911, 3912, 3913, 3914, 3915, 3916, 3917, 3918, 3919, 3920, 3921, 3922, 3923, 3924, 3925, 3926, 3927, 3928, 3929, 3930, 3931, 3932, 3933, 3934, 3935, 3936, 3937, 3938, 3939, 3940, 3941, 3942, 3943, 3944, 3945, 3946, 3947, 3948, 3949, 3950, 3951, 3952, 3953, 3954, 3955, 3956, 3957, 3958, 3959, 3960, 3961, 3962, 3963, 3964, 3965, 3966, 3967, 3968, 3969, 3970, 3971, 3972, 3973, 3974, 3975, 3976, 3977, 3978, 3979, 3980, 3981, 3982, 3983, 3984, 3985, 3986, 3987, 3988, 3989, 3990, 3991, 3992, 3993, 3994, 3995, 3996, 3997, 3998, 3999]
    representative:
      id: 3807
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9929751757601784, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.7145134381719036, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4744778934105518, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.988586608026392, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.5820432620381624, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5741659907042425, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.28408220877789586, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.199508154486991, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5133564495104193, enabled: true}
champion:
  fitness: 10
  generation: 9
  genome:
    id: 982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8914271682978312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.52798480432898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35869943638875385, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3466754188026062, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8680010220230063, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7412928473672045, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6700559509614334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48158064120606137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1829793209876436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45047879951661285, enabled: true}
history:
  - [0, 0.33193518169248, 0.004066489783467193, 0.033734715142171565, 0, 51, 1, 6, 10, 0]
  - [1, 1.2148291877122939, 0.01909843489588085, 0.1294860252959659, 0, 121, 1, 6, 10, 0]
  - [2, 1.2148291877122939, 0.012317045797158253, 0.12086306242636435, 0, 200, 1, 6, 10.01, 0.01]
  - [3, 6.331032400022574, 0.07777929238098129, 0.6401498656408949, 0, 374, 1, 6, 10, 0]
  - [4, 6.331032400022574, 0.08343737561870938, 0.655219487343195, 0, 400, 1, 6, 10, 0]
  - [5, 6.331032400022574, 0.11706375295957526, 0.7271837439279225, 0, 500, 1, 6, 10, 0]
  - [6, 6.331032400022574, 0.0640302592898661, 0.6298716721928707, 0, 600, 1, 6, 10, 0]
  - [7, 6.331032400022574, 0.1527942572220919, 0.8240972981525547, 0, 700, 2, 6, 10, 0]
  - [8, 6.331032400022574, 0.1363634614121109, 0.807421106458811, 0, 800, 1, 6, 10, 0]
  - [9, 10, 0.17594115559448775, 1.175996694286813, 0, 982, 1, 6, 10, 0]
  - [10, 10, 0.1211540269235218, 0.9980068415614434, 0, 1000, 1, 6, 10, 0]
  - [11, 10, 0.24206344055241108, 1.3188797736691438, 0, 1100, 1, 6, 10, 0]
  - [12, 10, 0.3442613057236926, 1.4099404123659953, 0, 1200, 1, 6, 10, 0]
  - [13, 10, 0.31194738284338824, 1.2908508564761794, 0, 1300, 1, 6, 10, 0]
  - [14, 10, 0.36436054690347547, 1.340435901055353, 0, 1400, 1, 6, 10.01, 0.01]
  - [15, 10, 0.5602702261152254, 1.7993212036191217, 0, 1500, 2, 6, 10, 0]
  - [16, 10, 0.44861746079644144, 1.514678936431998, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.32912771148922926, 1.1847523217035114, 0, 1700, 1, 6, 10.01, 0.01]
  - [18, 10, 0.42598378155247796, 1.4677889458124138, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.46380076248142743, 1.5056938746683894, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.6090390193561032, 1.927644057865461, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.6307744770164014, 1.8822524502267175, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.45539073633480315, 1.6925536069046814, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5488766038469928, 1.591235279671692, 0, 2300, 1, 6, 10.01, 0.01]
  - [24, 10, 0.5006641162106154, 1.5457241096856822, 0, 2400, 2, 6, 10, 0]
  - [25, 10, 0.48742849308249553, 1.6723149729263018, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.5626906591221889, 2.0399613885411814, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 0.469904636213591, 1.6110934661480163, 0, 2700, 2, 6, 10.01, 0.01]
  - [28, 10, 0.30452668485525475, 1.1369192340010696, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 0.2052072286913945, 1.0778207433362712, 0, 2900, 2, 6, 10, 0]
  - [30, 10, 0.3592553075154026, 1.5384341402005586, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 0.31525071212329836, 1.1978347562147051, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.5977362417843242, 1.7196097627810678, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 0.58229044198141, 1.5212073028393003, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 0.5762772687607419, 1.5326416855793632, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 0.3831544001919908, 1.3060625315344025, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 0.5750065318939706, 1.8882858464541736, 0, 3600, 1, 6, 10.01, 0.01]
  - [37, 10, 0.46868587864884176, 1.3370303417333835, 0, 3700, 1, 6, 10.09, 0.07]
  - [38, 10, 0.7181234885445739, 1.8616240226758862, 0, 3800, 1, 6, 10, 0]
# checksum fnv1a64 29d1cfd73c4ea53f
