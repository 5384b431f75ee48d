taugait_checkpoint: 1
generation: 99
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

rng: 15660552982402986630 10422316762204543166 11708021973948992377 4818425882352856960 15115646006027715211 5580800747202765098 14958905084520093555 314256279122769207 118362442761975288 2763884981652281316 2332053604206489417 9701696977029094781 3025166776702581991 4855015810826336422 15680092176938526971 4225543476183230902 559632814196468489 16285090560257586035 16227900545122056286 12034516250276562797 3828897945854738183 15178703610353732546 7370438455422107973 8383858710351396620 17035129633878005107 16438738937911878847 3121635182201846713 5410407755367363385 2017047214928909515 5238610744327954837 483672994717733091 3012037849926709334 6895770531843948488 14840278659500074925 12117030188565546424 10649920077007951450 1187856269558280734 14207606921141238411 12803043967585737896 3147543992369628547 1461405966497662819 17588541138447785322 4168529095192459698 13495323686501961483 13733081543515184792 15006443347515077129 5546411847728207530 4279709568069634985 1799976220354794854 16328963611731494033 11677486675805675615 16241600875674610087 14536891852660907396 17874429077919638569 17076234219897958415 8425091162892019891 2557787575214965562 2775131292933000162 5888012448907034989 6400996776226410347 7764044241070861596 15608545746151631706 15126220959866651045 14594448168968959150 5232136853722198906 11805206334617048911 13093402798043940181 7733140562652776965 10073177652547697955 4433253860651729799 17153008556614361167 3353200445155887799 11065377498109511056 13753376225411978685 229018278868574262 6773865129636371803 7093432956179026853 7834110270230134706 172454494552310878 3776389851251929267 3323109601006282709 1323299744824794275 14691217170657534701 16216666819030688769 965748929042515235 2424440317379605521 18308057516859222258 216058499316320819 7288545007643911571 4775499490899017896 11489580788274976872 11150894384435655991 10201384904395639622 2112561118316809101 12217981423730781839 3121401917161845273 11981281467095789108 17731668758756359366 4426207795904684124 10055762475980704210 7152000943316678637 97858461702916284 4269104410726253550 5999776812737010483 6562817964150905128 13608098664813456551 11172336985585591645 16360620637037343027 8992467991140857418 8090135198891232894 9823470049573787591 8377932093405575354 10560146799454064714 2514590292876979754 9231657283327991754 8063049148733641903 18024927379273181967 7762315168634745395 6555293494205832059 6865167435775420639 12690433539391615686 17380700172889309502 12388829126018768019 14007031069819962079 2650273893901074580 12553541323317461590 8998947015802275171 6569121243661533588 1637670452618684248 14453250226802562351 11704667659898979085 14840519497527965201 1673046275232024550 15335939351611806497 7497011241147894823 18272058345230102112 10584619907215946697 8986850132059802781 421062727630662020 628804449046603636 12953287298625499023 2211981386375388504 3692390465930695701 7878789411513482735 4919595543455300952 7722519452709888647 6027753520663468324 1747157785603251947 109595096894528045 751625976212771802 11507352836491870386 102656349377414537 2911470608819766648 7605443625296723128 9922258116330512158 682451330364449241 13515188508137333681 8096378732361945026 7184263176366747821 58441911920067455 16556673523569215917 7539790341627133995 12171059130365495405 10783914856149762762 5906092672525004942 13899735641276437118 5549481511915763249 13912843116324686964 1003292548791254698 18393075576740780124 14300758352733017295 7882621399971318220 16989524233663070287 13174997449354351495 6716537744322559974 4131662044201120681 8334723709808086466 6030694942345097442 1113160638406881484 3785779845379271508 4831517895789638384 7895000458748191484 4374798684460942426 16541929316890020469 3752191796502763752 5089852764875422446 3941334764506962096 152225194873749959 5127678725712914663 3607268560368542985 16984893192689932586 5281619458074784214 9463224293879043569 5439427836399834968 17185353695201813084 16493887392807541580 7653187648727257369 10943494639336288728 2245018011847830350 5737050396279545965 8585868633166294174 7235180896212161461 4621568982404021622 12948281819270146800 16451435031614546488 568976172838262516 12560421437498677272 3186371565741456820 8608830058377204859 846872354598700128 15718739636561560969 13698842459577128913 8035916692197149002 9696076284470267227 17489589142993612763 8940619230082493345 18372742955664026486 17412726854931177776 4312344526011685367 4142339801904175361 11223543088361800493 13167569526836539854 9346550484436543082 18302114481242637902 403204096586937453 15447802062932721732 14875219452253415174 13864686355169402994 8531689100175141889 1523156125476580115 1313730941453737217 9911288589690929708 4627268680627040257 1970797372592885499 1025885982722759965 10508403596991269517 7708257065653241186 12191280104390398304 7038459025858684492 6394164616833178423 7066336359334492917 10830580322465421624 14339081361513799523 3456510112700655673 6349194737141245147 17689664017551894847 5216685443552898342 11496554535931580957 13636785689875778651 17912255216612484460 2332813648718841218 1283702562944870365 6839892137590609042 9258628361624728762 15508493937877478432 5906386838730415641 7256940523073558211 11270529027114777757 10456224071368959976 2264430594599963960 6451259924048803999 8978187883476758357 11126683882273831130 5900913684903653993 8605770202058484331 2439325129854975155 9639494872051687202 6598949802351614652 15361040843369788555 12333391791223882978 13299516006968839276 15893225780361875693 10737341563219944134 14874754308927007630 4676097992974187597 2696032026946128248 4464432759506538456 13290318485257841250 11933855138705332268 10811489484536122925 9103550881723121722 1530724905613100631 14592631852435426346 1331955999455065895 14407404907128533444 5966104906167104392 4540919281517827004 6321447298540731982 8307775938326644851 5442567316623141741 15289570623051774858 18343793680887967571 5864009506951810809 8043786120791042375 9107444167049449230 17060368400285182387 241295500670891450 11648524058123783031 3987335319329353708 10441337294352930142 14262955773927996046 2514737312838254917 10011654767133601627 6492862011763843798 2268703372333120925 4736235975024003557 12856682960120892750 17193335060808536365 8285128445005524362 12722985898726083758 15791568309949326492 2965365687456209050 261
next_genome_id: 10000
next_species_id: 134
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [1, 12, 26], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 10, 22], [9, 7, 21], [10, 7, 23], [11, 7, 25], [12, 8, 27]]
  splits: [[1, 7, 11], [1, 8, 12], [3, 7, 9], [4, 7, 10]]
genomes:
  - id: 9900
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
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7515163738092465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2041611103819836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2404917226005564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.552742403579812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7457869308872391, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.356509367498168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6543751950103048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8458395736431731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.526165725109154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10297008526993222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5271124518748707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7356690990199504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8026979871736781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4415816216348438, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9525507251923424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18761904221892106, enabled: true}
  - id: 9902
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
      - {innovation: 2, source: 2, target: 5, weight: 2.2041611103819836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.0980089392117816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.17945314596839518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0156760815254184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15901837525864737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0119851002679983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33085674183076885, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10297008526993222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13655806881758054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7356690990199504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.1268596692216426, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111547974659512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4625562117914201, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5123765097558055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41017419640717356, enabled: true}
  - id: 9903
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
      - {innovation: 0, source: 0, target: 5, weight: 1.8428999594961746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5418929938899507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.408289737506013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6601347761981462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4775720392124694, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9993241081497664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.9628759056377232, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3403841275722588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0535232425094794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7305352079583229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0451048364520266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7356690990199504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15139365830252527, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8026979871736781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3958518650494205, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4625562117914201, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4245430087866154, enabled: true}
  - id: 9904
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.01599731061729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5941057618155892, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.408289737506013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6601347761981462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045753235399397685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45101601126909985, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.0015093938718156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9153799033124521, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8458395736431731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9231796672954807, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.13863529019443652, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0451048364520266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7356690990199504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3563497085724616, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7688344500354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111547974659512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4625562117914201, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1876106230962084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4510614347682997, enabled: true}
  - id: 9905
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
      - {innovation: 0, source: 0, target: 5, weight: 1.5047384397195702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.408289737506013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2404917226005564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8729847694105213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.356509367498168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6543751950103048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8458395736431731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2126075256076264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10297008526993222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43102479991676523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1893178191989272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7603309415204944, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29065867372281884, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9525507251923424, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41017419640717356, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.01599731061729, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.408289737506013, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6601347761981462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045753235399397685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.305828481848055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43528752083925426, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6543751950103048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0129887700915827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2126075256076264, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10297008526993222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43102479991676523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45568812212123155, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8026979871736781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.44512105902477705, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4625562117914201, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6705221680731035, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3092623726770505, enabled: true}
  - id: 9907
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
      - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7695019719889054, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2404917226005564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8251230262098687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.660365166324847, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9999748141153687, enabled: true}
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
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7515163738092465, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5418929938899507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.6467792974753448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6601347761981462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045753235399397685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9993241081497664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6455113714575382, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6543751950103048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0535232425094794, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7305352079583229, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0451048364520266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7356690990199504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1446371248384053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0621186769003392, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4625562117914201, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18761904221892106, enabled: true}
  - id: 9909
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
      - {innovation: 1, source: 1, target: 5, weight: -0.5418929938899507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.2041611103819836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6601347761981462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045753235399397685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9993241081497664, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1905110740905782, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.15901837525864737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8458395736431731, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6580325864436356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10297008526993222, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43102479991676523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.201257272949685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4925627691353025, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8026979871736781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09828851101790512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4625562117914201, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6517106705627496, enabled: true}
  - id: 9910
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
      - {innovation: 2, source: 2, target: 5, weight: 1.6425453015555622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6601347761981462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.045753235399397685, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.356509367498168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6543751950103048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0129887700915827, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.526165725109154, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.43102479991676523, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1572326599621408, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.0972985797093635, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22111547974659512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4625562117914201, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41017419640717356, enabled: true}
  - id: 9911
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
  - id: 9912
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
  - id: 9913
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
  - id: 9914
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
      - {innovation: 5, source: 0, target: 6, weight: 0.7850026683452056, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8748958586567281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0817794278302926, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306094765040804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7294023842564876, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8519056655802845, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8543487789369395, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3448877395748844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1530693266360976, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9362870773791505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.695946645051958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 9915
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
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28608335154536557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8139564716374441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9328614888681899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4713720342572143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.53461313060261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6607633772671456, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.617174714380605, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9089051340719552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5629329193006367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.400263689373559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17765647973382254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3448877395748844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17301505502795933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9362870773791505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.695946645051958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6639844358730154, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0613629637980204, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3490093323849184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19321791972946856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6492178795605246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6414318786826667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4276738410017837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6478775911508357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2360925775015767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.320194762397842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5192206767580393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9709581101548213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.530697177643741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.852723021431547, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3605610608366172, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.227006124829995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.85725875588856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2410109258759796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.695946645051958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 9917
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.433886732045841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24448055631053223, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9328614888681899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8998905548391887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5891929625872998, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4853344077868105, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.057176783493467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7215570911708413, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09421536066742234, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8404701599489113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.530697177643741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5038313903168055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2781252828981529, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.270935154769675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.280826924017934, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2410109258759796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.695946645051958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.125667777059566, enabled: true}
  - id: 9918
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3693688666908441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4625907215810647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07692238518008772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8998905548391887, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3064303572714588, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6478775911508357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6346466769352277, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.320194762397842, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5629329193006367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6061652091102251, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2787795254199008, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11442338684531861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.121848779190741, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1818294214000169, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -2.2410109258759796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.695946645051958, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9766621464793253, enabled: true}
  - id: 9919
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
      - {innovation: 1, source: 1, target: 5, weight: 1.8139564716374441, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07692238518008772, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4713720342572143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.53461313060261, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0755209348197663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8748958586567281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9089051340719552, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.06306094765040804, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.400263689373559, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03173468346233599, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4507558635459208, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6024642304995637, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 5.041185208386335, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9486459358121073, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9362870773791505, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5911682375544033, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6620946797107938, enabled: true}
  - id: 9920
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
  - id: 9921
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
      - {innovation: 15, source: 0, target: 8, weight: -0.04240650437582416, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5715642003803107, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6488406132545044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3207900718180312, enabled: true}
  - id: 9922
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
      - {innovation: 5, source: 0, target: 6, weight: -1.8740586569879505, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.250743624645329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.8870279835555532, enabled: true}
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
      - {innovation: 19, source: 4, target: 8, weight: -3.4699206874337443, enabled: true}
  - id: 9923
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9157953781314899, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.068343723127767, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3888826796289696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18876915548065146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.250743624645329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8660867649254501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0577787778758343, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.058884416939731565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.593680536724474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1768196207788297, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.092011314028148, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4167985287277277, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43358962699787074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0796092159034476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4699206874337443, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3079536861013116, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6634008737353083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.422961941414977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3951250275177625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20039494772827338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5809638885779331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03508070984163303, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2519572461567834, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9681848464078364, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8127002925550924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04072441700871865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1065531984552306, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8452426583662525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4578590945805385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0457934068769463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059757537123602544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.901403987103445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5077008359215619, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.112363862124072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.058884416939731565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.578001120067265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5349756847743947, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0796092159034476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.20843662038581, enabled: true}
  - id: 9926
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
      - {innovation: 0, source: 0, target: 5, weight: 1.1524835123992356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4578590945805385, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5324694019776453, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.038835981754836046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5024117916334527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.180088645975781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.250743624645329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6893056830750797, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6678970227327323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2903139335311044, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.49030497632033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1102669165587762, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.4120808285611486, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0796092159034476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8452426583662525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7674497419487962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9932836886506506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0503972513221385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.059757537123602544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.901403987103445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27463827219865256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.112363862124072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2413678678659863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.02367977927765838, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.49030497632033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9894222801931873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.225142565764221, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.259388807306617, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5715642003803107, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9997143201163243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.17193201667283198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4699206874337443, enabled: true}
  - id: 9928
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
  - id: 9929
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6801593249138261, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.450422940238841, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0457934068769463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9504524535532457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7180010051787699, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27852138346084404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329178820910897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4125722222856578, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1320263579412579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.578001120067265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1070874451802295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8127002925550924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0796092159034476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.6579770148616375, enabled: true}
  - id: 9930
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
      - {innovation: 2, source: 2, target: 5, weight: -0.3888826796289696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.18876915548065146, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0503972513221385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.250743624645329, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329178820910897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.535373111147485, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.058884416939731565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.49030497632033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4205824434805534, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0902904530702886, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2336735847636695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04313655735652766, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0796092159034476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4699206874337443, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.32475994520055607, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8997032501363438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0457934068769463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3010434657071794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5187491201103704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6329178820910897, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1154641567190893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.058884416939731565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.578001120067265, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0456994674577467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6681252394413917, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4058917221436666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.061099321823029, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9932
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
  - id: 9933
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
  - id: 9934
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
      - {innovation: 8, source: 3, target: 6, weight: -1.4378066316049667, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5699615910873377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8727902251825372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2375265879328137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1711303931994164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3491156452090445, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7138006259069605, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005243987025938757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3810359462986166, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9201725356279091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5788343408488346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15838733892076717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30659569944216686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.131016864830818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4853554180063072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13542685938194132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.954052130944637, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2510432828708278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4900933980343616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8648143262382664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24524727262865964, enabled: true}
  - id: 9936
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3475991550315445, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.621615650198276, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6190224944361338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7386910212441316, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6852854841803512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8620484279157994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0164525515144607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6963024108829785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3853729792127916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3766518755555217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.995201437391563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5468274217747429, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.49707441916759726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1343778342122084, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0101750068181103, enabled: true}
  - id: 9937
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
      - {innovation: 0, source: 0, target: 5, weight: 2.58444770570579, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5244503298162506, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6190224944361338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9623925211229012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30659569944216686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20038773156835632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7922435916288715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29850002207212256, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6963024108829785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21564201922363285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2510432828708278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4900933980343616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8648143262382664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7698495211021159, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9201725356279091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.196490073621026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.027695018677002248, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6190224944361338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30659569944216686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7577018167350964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7922435916288715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9394088537244949, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6963024108829785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.582313722152441, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2510432828708278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4900933980343616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7980794070917598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8684928747625236, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2901448558068844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2074973976210277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08207757141363259, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15838733892076717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8264313576896326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0626993963882112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9528005121694363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3630498986560511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4701866823185788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5699615910873377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0158782166463702, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3853729792127916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1310945308121565, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3104841295925067, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42247024501568986, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02043147602033335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005243987025938757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1533632662347403, enabled: true}
  - id: 9940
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
      - {innovation: 2, source: 2, target: 5, weight: -0.004907739526990584, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6190224944361338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30659569944216686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6852854841803512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2171558183502349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1761777490525351, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.272368747160565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9003180081161741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21564201922363285, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2510432828708278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4900933980343616, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8648143262382664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8002114457756554, enabled: true}
  - id: 9941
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
      - {innovation: 0, source: 0, target: 5, weight: 1.9201725356279091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2074973976210277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15838733892076717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49270732667709816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6104238026821782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46251376383244025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3516752678995052, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8620484279157994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.626007698848647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6963024108829785, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7230738951800688, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9096901916039573, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2510432828708278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02043147602033335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8648143262382664, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3977210517571925, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9201725356279091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7605077971991392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3650480574726382, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6190224944361338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0626993963882112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6852854841803512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8620484279157994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.626007698848647, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.227138109606111, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8380935231042627, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.789314994762619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.2510432828708278, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1212950747556489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02043147602033335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005243987025938757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3810359462986166, enabled: true}
  - id: 9943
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
  - id: 9944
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
      - {innovation: 1, source: 1, target: 5, weight: 1.9213831277946856, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5579321002079873, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03976541686923944, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.026417748530056406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0626993963882112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.131016864830818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3630498986560511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8620484279157994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7015116065195042, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1171367200280757, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5699615910873377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5600342116489715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3853729792127916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.535853562219943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.995201437391563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7908388935093045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02043147602033335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005243987025938757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.08525626551358317, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9201725356279091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2074973976210277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.15838733892076717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06903419031387745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0626993963882112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.334973901398008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8620484279157994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.248259662457024, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5214120979234576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3853729792127916, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45037923403628577, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.995201437391563, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.050902042669057485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02043147602033335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.005243987025938757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3810359462986166, enabled: true}
  - id: 9946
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
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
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
      - {innovation: 2, source: 2, target: 5, weight: 0.8491756384528184, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0564309297954273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8218228587712431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.022535686438933153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.15114536048041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.48770574220945306, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1742067537751257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.628712313165887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.64637575364961, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9657666280148947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.05012481798890356, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 9948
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
  - id: 9949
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
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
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
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 9950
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
      - {innovation: 2, source: 2, target: 5, weight: -1.9506672696696021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23875245159350622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19830920833726112, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.886812982692778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2765733938695474, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6087863923301, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3452017011800224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8463375716600284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3083767484131816, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8853398145104198, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7947114849918351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10796908466535016, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.022535686438933153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8746628915528811, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.4148426833365826, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39623851800125875, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14484771669524024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1742067537751257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5900644496282266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.844270671536388, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.9528389360706866, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0341969974646235, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32884449563416207, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.993830145328778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0564309297954273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3875111286975605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1074430701927518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3613365894431906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.4428956227756435, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5267097260717157, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1742067537751257, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.438368392142187, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.1652628130630145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9657666280148947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12272784907539969, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4128850360444134, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.0341969974646235, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2726096536775934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.125462710745384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2564458001247129, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3185050604997336, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.983133786322023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.5513834758606717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6244722190651713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19098397141466528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.750686868532283, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.628712313165887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.38416040732195694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3684509838345924, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.04258931946283151, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9657666280148947, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4355893160062607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.894914606865668, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2726096536775934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.125462710745384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7583234177954778, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19098397141466528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.750686868532283, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.628712313165887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8839855296153516, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4796321556955713, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.894914606865668, enabled: true}
  - id: 9955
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
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4556755514604958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.027107367584385478, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.013760254781963521, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5276939599155925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 9956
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
      - {innovation: 1, source: 1, target: 5, weight: -1.146823376546094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.125462710745384, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9898054858510861, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.9334641330716327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7053630696749315, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.7885410111981517, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.628712313165887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2702117425791783, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4355893160062607, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19840430369964246, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.894914606865668, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2726096536775934, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6811755015937806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0564309297954273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7947114849918351, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26304551318095015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.15114536048041, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07523966251249753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.19098397141466528, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49496455233761805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.628712313165887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.844270671536388, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9818287502978431, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.142143499563187, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.386920689976173, enabled: true}
  - id: 9958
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
      - {innovation: 0, source: 0, target: 5, weight: -1.2511055850535306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9407239386006947, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15206615507999044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3246144367808808, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1599172172375254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8726378045568555, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16146794006552506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 9959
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6383789137780981, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8880670690568977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3888322344708971, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5803894257493136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.1071706535869987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.324961891035951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1052871717564659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45171700198516657, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.3531702701541337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.38157305946328984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8430154031053831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2606319439697352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7055483086151588, enabled: true}
  - id: 9960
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
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6981001145688039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43135266898554026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10401575806403329, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9734702823470687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9384786695786043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.350958901411281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.034005419194717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.062398729978158596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7109833026705249, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0627459660709686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0066799564871656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5353714836238543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6419182445625966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5582724842015518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 9962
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
  - id: 9963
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
      - {innovation: 3, source: 3, target: 5, weight: -0.6288253460858724, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9734702823470687, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.189997391676557, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3753431220719028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4828215138580658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.062398729978158596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4542220820388774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4881230410518174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8152528196272635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.17102987043708595, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3030108943566137, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3626118018542994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39571705445111144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2071514844888749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34192386282784526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9294894742709958, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.110567563780678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -5.140183542976418, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8986860587298564, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4542220820388774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8152528196272635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4398757379017986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7999031729772921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3214354727724418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 9965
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
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3345012531028524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3810874733201237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2688802909459804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2391537479470176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.062398729978158596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4542220820388774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0503959913843803, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7898688918815104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7999031729772921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3929834754459764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6064548989573413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3895764689896186, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.744175245499672, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9384786695786043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.350958901411281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7174639241008499, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.062398729978158596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6742712736875991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5013127893729756, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8075892847505575, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15672706872091963, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7999031729772921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6419182445625966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3929834754459764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 9967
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
      - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3933190726555176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7385437873154834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8809672461489622, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2688802909459804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.350958901411281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.45880467200294106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4592849240910042, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0066799564871656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.024180372564316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5582724842015518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3961036653423222, enabled: true}
  - id: 9968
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
      - {innovation: 1, source: 1, target: 5, weight: -0.06483951414813516, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3012583789056551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34192386282784526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2688802909459804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.323422727554643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.062398729978158596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.900666558901171, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7872004723075507, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9733377558000869, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6371570995270255, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3929834754459764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0440099585486278, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4008761524594676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4843471779879984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5903978976134068, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08009008934191453, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2379147213488197, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.350958901411281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.034005419194717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.19885654646489065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5221444184698519, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.7114502288490894, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.3918338806380355, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7999031729772921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6419182445625966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4297270522192914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 9970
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
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.431977887654801, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0593476678103935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34192386282784526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2688802909459804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2391537479470176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.062398729978158596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4542220820388774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8152528196272635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7999031729772921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.00498013515455864, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.973092640920217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8855932725781077, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4419742698035283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43135266898554026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34192386282784526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9384786695786043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.350958901411281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28661227443300574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3187147349607553, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8152528196272635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7999031729772921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6419182445625966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5582724842015518, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6792511330955628, enabled: true}
  - id: 9972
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
      - {innovation: 0, source: 0, target: 5, weight: 0.45051576942764093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19483121628579947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3345012531028524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34192386282784526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.2688802909459804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.2391537479470176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7633627663289317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.467210991343922, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.062398729978158596, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4900673586083277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7424951857667224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7999031729772921, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3929834754459764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 9973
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
      - {innovation: 12, source: 2, target: 7, weight: -1.4542220820388774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2250058472458039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8152528196272635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1467040435496194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.082083443976745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6419182445625966, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9702391919467228, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005453990543365428, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36969171482527213, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3256554162302474, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1485788100707743, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4915347802042143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1417358474583048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.062319609129120046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4844113549638378, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.012610498850298746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.019764305068428634, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0452724254983456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9816766282882703, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1971196263657324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3814141439311158, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.47509181636024167, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9976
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.012610498850298746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.855358838300166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9101104152372699, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.890879734078085, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21710062205752712, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.44626550066615134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8745891841698197, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8211829033631337, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3609200977891989, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9978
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
      - {innovation: 5, source: 0, target: 6, weight: -1.6004021336823904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5959457822943353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.36689749683461, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.444135603917297, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5536162404683482, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9979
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
      - {innovation: 0, source: 0, target: 5, weight: 0.012610498850298746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3442459814007064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7880639876301228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9496598609522287, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15056976189814864, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6895066209053162, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1538296598113416, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5703794712507477, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9980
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
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.012610498850298746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.855358838300166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4609085965195429, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.138614637761868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.9460694049036116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6753241027640762, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.305911532792646, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.19597234772213135, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.004976703180716, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9981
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
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7911856895229729, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2032598683791192, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10555614456039886, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9982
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
      - {innovation: 2, source: 2, target: 5, weight: -0.9339599412815859, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6907314117627047, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3727453059558203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.47260687032464643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20220578288764823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.7998567381244452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9427805285055697, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.1210980141567184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6321873668855402, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.314627126387683, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.012610498850298746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.855358838300166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1955728206043275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49652567828391037, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.639810785938649, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.2221176212510705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.385012016858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3293227048981964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.14975444767938084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3810448125777504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4733227523636007, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.855358838300166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.321091618968146, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2152018291098579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18663843858794404, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.0301039999280754, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41054902856167785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.004415061332016856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.153720522394988, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0476174415613615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.878780921844745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3097358221077772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2985817667267827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8641438153193137, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07572742054801429, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9986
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
      - {innovation: 0, source: 0, target: 5, weight: 0.04026468400603438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.855358838300166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9623035666411837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1951508832591164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21530418399226636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6911914111533315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9987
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
  - id: 9988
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
      - {innovation: 1, source: 1, target: 5, weight: 1.939473872373497, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.025547878933990076, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28595717893728934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3127279814873187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8051977724619062, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9881235148282465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8118576494368781, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9467753764548463, enabled: true}
  - id: 9989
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
  - id: 9990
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16385949670871272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.696623616518903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.415233233557062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3330016756783127, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9902482767923306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4532645133337928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3417422262192065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0897053207310008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 9991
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
  - id: 9992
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
      - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9112665832247846, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3420820053232922, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9233364664009156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.7200872854476763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0726210371247652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5167350628603014, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0451048364520266, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8701593850731748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8733471954812888, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7192169177829084, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0600668563240776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8897322790368469, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.213867388306971, enabled: true}
  - id: 9993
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3679660536781295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.135164626968262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0457934068769463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.437438547217826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.862263294803258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7279952492547916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8965951155078695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1949601167195238, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.49030497632033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8388844583729469, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.901193755956251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8127002925550924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06870509355382959, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43358962699787074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1964116528757851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.700913492615342, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8311970826664312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.3947950578688335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0457934068769463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.731940547891906, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3645712352976982, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8714304878851598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5740081421843284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7279952492547916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8965951155078695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6741002334575685, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8388844583729469, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.901193755956251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8127002925550924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1346374258948038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43358962699787074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.156045654235139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.700913492615342, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7556246352692388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.135164626968262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.021342518068357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2028603628712488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0400611230414114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.862263294803258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7279952492547916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6416490990787382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3523166722746247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.49030497632033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8388844583729469, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.901193755956251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8127002925550924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.203235309809946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43358962699787074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.156045654235139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.700913492615342, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41907847786466573, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.135164626968262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6978613305106007, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.974435017350698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2639750146572197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.862263294803258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7279952492547916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8965951155078695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.49030497632033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6921849189695891, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.901193755956251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.7750426585834098, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1346374258948038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43358962699787074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.156045654235139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4183586230281553, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7556246352692388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2618832780810707, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0457934068769463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.437438547217826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3794913857650568, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7279952492547916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0803885167939025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8965951155078695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8801216269573038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8388844583729469, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.919938158004167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8127002925550924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1346374258948038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.317090632642173, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.156045654235139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.700913492615342, enabled: true}
  - id: 9998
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7121573925240496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.47965462303296, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0457934068769463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.495389124530494, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6306503475850482, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.085488135624752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.862263294803258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7279952492547916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7320096696863051, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8965951155078695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.729614209954133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.8614857714862385, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8388844583729469, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.901193755956251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.079303979411679, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1346374258948038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43358962699787074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.156045654235139, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.700913492615342, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7556246352692388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.135164626968262, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8825944307402804, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6095873805269363, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.437438547217826, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1953299038800067, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.862263294803258, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7279952492547916, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8965951155078695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5988608742246615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.49030497632033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8388844583729469, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.901193755956251, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8127002925550924, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1346374258948038, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5039850467990777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7809658267360269, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.700913492615342, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 7
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911]
    representative:
      id: 9818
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
        - {innovation: 1, source: 1, target: 5, weight: -0.2554937566927169, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6723686995599603, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9753326589221127, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.4522810479469779, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0229712003773794, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.356509367498168, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6543751950103048, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8458395736431731, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.088048880363621, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0451048364520266, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.5258572914308968, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.6914978733551007, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9353475159976297, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.4501676501847935, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.22111547974659512, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.4625562117914201, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9778640581562968, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4245430087866154, enabled: true}
  - id: 102
    best_fitness: 10
    last_improved: 98
    created: 80
    members: [9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919]
    representative:
      id: 9893
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.126508068672273, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.7753634742515525, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.07143784595346347, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.42487742210496504, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.687745648267098, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.2054503372958596, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8970399869966333, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8748958586567281, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9841837820576969, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.06559573633356852, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.400263689373559, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.667840366032216, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.004510761345320857, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6341502869310072, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.4087475502603137, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 5.495110922347282, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4505732624723062, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -2.2410109258759796, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5505436339010312, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.07039213852248438, enabled: true}
  - id: 111
    best_fitness: 9.588058416627504
    last_improved: 94
    created: 85
    members: [9920, 9922, 9923, 9925, 9926, 9927, 9929, 9930, 9931, 9977, 9979, 9984, 9989, 9993, 9994, 9995, 9996, 9998, 9999]
    representative:
      id: 9834
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9157953781314899, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.9614526346826135, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.6158189575569608, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.11304623224903154, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3449742264853126, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4653197282728896, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.5310299205446933, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6329178820910897, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.1330829965364917, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.058884416939731565, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.49030497632033, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8151928106707149, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -4.307182881978318, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6545993381837727, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.01480272056601839, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0796092159034476, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.593544161644867, enabled: true}
  - id: 114
    best_fitness: 10
    last_improved: 93
    created: 87
    members: [9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945]
    representative:
      id: 9847
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.35498359840150684, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.196490073621026, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.32618586204111577, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6190224944361338, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.49160902247759286, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.30659569944216686, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6852854841803512, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.38303165447245213, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8280796506443192, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.626007698848647, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.1080402960987572, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.5775348128927067, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6963024108829785, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.9474221399917698, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.21564201922363285, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.6719067009739832, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.025478748381411842, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4669114368566496, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8648143262382664, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.8684928747625236, enabled: true}
  - id: 119
    best_fitness: 10
    last_improved: 96
    created: 90
    members: [9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959]
    representative:
      id: 9863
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
        - {innovation: 0, source: 0, target: 5, weight: -0.2726096536775934, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5836785490011962, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.7783086544372937, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.0909603660633231, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.125462710745384, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.11648222790370105, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.26304551318095015, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.983133786322023, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.5513834758606717, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8639043497692376, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.19098397141466528, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.750686868532283, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.628712313165887, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.03832915633924466, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.420771744354482, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.3393331979169583, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9657666280148947, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.4355893160062607, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.723429219793885, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.894914606865668, enabled: true}
  - id: 120
    best_fitness: 9.65003870984764
    last_improved: 98
    created: 91
    members: [9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973]
    representative:
      id: 9872
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0757528924623363, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5658249515683414, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8666931186798443, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.3345012531028524, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.38088875717344606, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.34192386282784526, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.2688802909459804, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.2391537479470176, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -4.2519343169364205, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8516009044308086, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.692055479632816, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.32230713834234703, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.4542220820388774, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.2613641176670154, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.8152528196272635, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.2630832197495397, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.6758188544487798, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0063657908280659, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.3929834754459764, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.3719972763115241, enabled: true}
  - id: 126
    best_fitness: 8.847760903656866
    last_improved: 98
    created: 95
    members: [9924, 9974, 9975, 9976, 9978, 9980, 9981, 9982, 9983, 9985, 9986, 9987, 9988, 9990, 9997]
    representative:
      id: 9836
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
        - {innovation: 3, source: 3, target: 5, weight: -0.3457179013453245, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7797167478669212, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7955178302238705, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.561490016483985, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.850765911666815, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.3284339909177705, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6354745124297447, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.7079391488178336, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0072856790029898, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.5050781130653634, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.18857113682286186, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.9461383509116277, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.6312952642445381, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.30650281547529, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8922837401763686, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.7147969416836597, enabled: true}
  - id: 130
    best_fitness: 0.5408758678638735
    last_improved: 98
    created: 98
    members: [9991, 9992]
    representative:
      id: 9814
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.10485420802628687, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.4299301718465008, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9112665832247846, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.052370803644763875, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.045753235399397685, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9233364664009156, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.356509367498168, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.0726210371247652, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.37923922740063243, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5167350628603014, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.14788865709023616, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0451048364520266, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.593827285378221, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8701593850731748, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.9447694192165283, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.7192169177829084, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.0600668563240776, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2218713007848483, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.10156603900340899, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.213867388306971, enabled: true}
  - id: 132
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9921, 9932]
    representative:
      id: 9921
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
        - {innovation: 15, source: 0, target: 8, weight: -0.04240650437582416, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5715642003803107, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7463415345502409, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6488406132545044, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.3207900718180312, enabled: true}
  - id: 133
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9928]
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
# checksum fnv1a64 8014ad50c6e8cba3
