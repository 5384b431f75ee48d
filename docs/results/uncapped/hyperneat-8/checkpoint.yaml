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

rng: 8734105860070759479 12584577993060582387 10821151945185679468 3845102007493625359 8587950839198679078 16627299123948760508 11633659985181995014 438894914727733676 101842172231267920 535111423428558655 5390281661154010130 13835771156522748513 10923530281564674809 5040810547437926093 372737345829421881 12821481810928524419 12144067666717056686 13995048416136723660 7116875254696516643 5353348906631378240 785853841871559950 4847852474460786342 6951221636455962794 6859072791652190176 17335547438911896345 10943975895639635344 7594291742035199423 3563065958189571591 16171163026062211029 5781239483262807839 17257259848687039838 6213618026064576367 18426499098645611148 6651358006080409897 16390021018907238761 17769437740208556181 457273433435033037 4623785121453437485 3530502182431703077 15315651245005568748 16957506222259041607 10549946349382428086 14743503581446980812 11379336808166434181 1438061344397590020 6785696260402007124 3836872543926465045 16048118268675988647 6507873883725216795 1645529076170733018 13227217150612567710 2580434731636088805 14211264644445163025 4723777700795264603 1830389508370976145 3881316533208049437 4769013330067081352 9854473260248631891 5827921199988763432 15783747927192566688 16976813923360086301 199690350679456706 9969890943964552666 16574440120339090077 6490473817070392963 15966018285930492234 7448525233753172746 3556221932805857129 7111311742628522609 16761949462168605624 9646403426628877828 11430836341976853828 15286393334640425717 14882179832778203329 16417169304548186264 4983964382123604059 8828633097097132198 7889600388196162488 5416144044651904924 3684995721763107239 11891081042691608272 8009765942277346036 15113730809883133031 2096949349177091457 5896095755816476135 443747466231822256 8084232788539437620 14804957598529977638 13898242973766809942 4301791335152400301 391902113480406097 7755009154800989175 7308249263446717028 11979681615937568941 5137047369565928341 288578240604031617 13886266153989932326 15461264767232249555 5702003820852620574 14090020473753177241 13873155319770893756 17799214940907299815 4899363436256642778 3375318447992570024 5717176396636258924 7538804488598807420 4514542739465235997 18351714345686553641 11814898343532081894 3492209514934643818 5979939583402158546 6038964453623814295 7674670411138371183 8842593985230720840 6614397544874591746 4441679243901299800 18205812155858071483 7801415452747816334 16718007904315082121 8855139011380233283 8510549558689015901 16921612615222855086 17403918557312362876 2992487403340087670 158427119452741261 7930866787118686139 13744877015378392162 9213608851544360174 9911422134278125914 2199950218302382533 3248101762302285266 14838146175434639414 17942062100682938478 9197601356281153114 17610820179883716187 15136234256437993037 864960588580792734 1169338488989864373 9025693766990088555 3001211386180719515 15767368513968035917 2125013911495796654 13254448073351176727 15034204649542463594 924119553023743010 17758398961581667681 11207980653934251916 15347343252050703567 11262641677893859627 11040246272439153938 2724031778138839247 10806167229929431206 15688872413724282559 6469608716516648891 13107578166154834204 15884727737443030991 9096806627053612182 4202365083316806698 15718392587092165787 11671690602172462530 14050345210761748997 16582623297149791885 17726813023884804077 12042865471776623109 2530300760558903357 8639203313401542216 8083353513874933689 12119043959990570003 10721549819803058044 9529499974823923667 13917586217786212621 9922619605360387984 7289648923657674397 14714046756649920441 4339547946875533147 17690918200372633630 3113666267497350614 3599621528238310987 15241616272475380488 5694254772102954468 3106091715083769946 5961131248439101425 12293690392357935932 8906997988268056656 8012066601742053786 13985712628210706702 9854799935046560154 17059547565477475498 14581123762241288265 13657162776431462800 9257073734272707225 6099928655058070405 12187194253029041754 6566483671971672875 260743934321803735 14231947237651021931 13343900688782214720 8436321575579163529 7283750231810538636 13969433427542260114 4098267690261318466 12702146304663998560 7080261934512795629 13627914677968886883 18192790602619707913 10244150965146554827 7683846706583691702 1535371109354625897 1283670435631838131 3985203205322554989 638750841947105330 12242594807090262789 17954360303001923122 10101394785297076614 919838001371252243 14928806249008414981 6269993877165765764 3105041027096976120 17839529507799753757 17825519191954170684 4594034398593855507 6657866997843563886 1649412489987438218 6010286580929930610 7639070052279147963 11247992808418781160 2215010498543618777 7587431171840574432 8434716241573382651 15570053177384764958 991324715535955795 2224332737554649619 16815972764533256996 12801836930512025099 7450230406078474307 2354842975419060627 9253154445902203300 5952342881972126483 5560142987740150852 2123934231119906128 15173828427719918431 2313893455632005136 7531999368390703841 9263946925579087098 1623496133648901029 3313873104173988895 14679021303850882365 9733560065460546368 5255827993083397067 10114678140963678517 15837860357784605923 14482638722758983585 7577203810886412367 15348487513848470437 15470063694581296399 4842792023013564608 12882766097469923119 568118820007652505 3626771357579077914 15359919812830890684 12536540122087619468 797684911970042228 13259779936301103018 12155425925540756869 15740632259143070617 17385189766646710405 6683869841424745949 9206268440655253067 18071424981903014059 3523006280577614173 8613840870543268756 3240901073756865775 2887045798813466868 15357586560544541975 14051635540300048171 18364158713146707092 12667193350029921048 9564447715872621941 6474714146117720699 17844942252483564205 12486792259144813682 7218475549742783513 13383531746583844648 14596502961521574688 2682001320350464849 13708681981982841796 447803069088148995 1201411246276887554 11363572547670196192 6505016252245645664 1860048046850077320 15302439371875474348 9833196566233908027 15229360107585184423 3602587823659259658 11726804549933992463 8409278044561319780 2864441776518873888 5702743702652244158 15496499653580475592 11339323059637465916 13627085011578443349 16749105820922563930 16417316457671300273 10849951997543920614 15363509186073862655 6444572701107658535 756014600774223857 8075258014195178357 15745509184246376449 16743721801911871324 1309197508641447997 120
next_genome_id: 10100
next_species_id: 32
threshold: 6
innovations:
  next_node: 14
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 12, 20], [1, 5, 1], [1, 6, 6], [1, 9, 14], [2, 5, 2], [2, 6, 7], [2, 8, 12], [3, 5, 3], [3, 6, 8], [3, 11, 18], [3, 13, 22], [4, 5, 4], [4, 6, 9], [4, 10, 16], [7, 5, 11], [8, 6, 13], [9, 5, 15], [10, 5, 17], [11, 5, 19], [12, 6, 21], [13, 6, 23]]
  splits: [[0, 5, 7], [0, 6, 12], [1, 5, 9], [2, 6, 8], [3, 5, 11], [3, 6, 13], [4, 5, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.24109615681917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.461066292413106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45920644452404186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3350055283268516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.060386522835741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1590686812977815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.416310004845567, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4677856103881078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.359799049973199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.28385515616212753, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.902002385323735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7827189972340753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2690463314905194, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.153785470024317, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0068724116749483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15781347732737838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08704450480984499, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.0704892415048897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2489467070159446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9672802684094368, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.00539735124860985, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.5349938533918115, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3098081189198116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9272918064274355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.263766801706648, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.11195673558928099, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4292595390837164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.019765668831176947, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.518859975320755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1042097294257482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4731066550546188, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2218257312714862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3609163312786334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8132939434320903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.43768501875387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0285773566229754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8401477186764816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3257775682088564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7347707248737716, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9714080316860934, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1590686812977815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14513736354370121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14000244132745587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.495043683290155, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8250440837289499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20168628838953154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47164715552842307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26252342266574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2737883055526966, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.43768501875387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5883274695812895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5265872194422603, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08804177512606337, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30798435251905265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8132939434320903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24009874423104982, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0285773566229754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5317410952563522, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9272918064274355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30798435251905265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26252342266574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06604908426773548, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3098081189198116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8114271689344745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20168628838953154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1632596132064985, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.378002888792849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6098257181695663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.24109615681917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4677856103881078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3098081189198116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0885898805854124, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.019272372386458014, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2869500662037863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.566146492558413, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9550917558843373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.923743410367591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.579277247917436, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3098081189198116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8904497130369062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15781347732737838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3521500285090835, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26252342266574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5204707558250928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.518859975320755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14803849442402472, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9197579587056253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47164715552842307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.636169191882332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40792446331088555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14513736354370121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6908403829993589, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0709551126687606, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9272918064274355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4502369644744786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2218257312714862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3609163312786334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9264440349571332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044572090873421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.307007107509499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7255156053198475, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5566645788054302, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3609163312786334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5295984045777592, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40792446331088555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14513736354370121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6627998817422608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1592651883893166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9272918064274355, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20168628838953154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8198782858028033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26252342266574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3008192811746316, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14513736354370121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2128541289852484, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33623434208235203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.008176454814098955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6210158325174696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6518944330147969, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9688798068737863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45575949499944834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.157267414808055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.6362113389099195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6724483919334963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8198782858028033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.671622908497613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2489467070159446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9672802684094368, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.43768501875387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09031297834351432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.771602995339293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39598885366013103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8357462009103953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.64517855970583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.5424997325746235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09031297834351432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.571663292019745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5099322845924961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.421228587874469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2489467070159446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044572090873421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9615131807608946, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48280439061373004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0068724116749483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4502369644744786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47438612928401214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3609163312786334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.707802717861271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6626003116344025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.571663292019745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15781347732737838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3350055283268516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.555733379722261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2489467070159446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9672802684094368, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18006116205015593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.329189496345205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1344136857895704, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0068724116749483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47164715552842307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.47716125463972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4239454927654884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.571663292019745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3503253431367957, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.555733379722261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6038358320301925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.989772962907987, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14000244132745587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.605653112364415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47164715552842307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3609163312786334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.631273119996536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18006116205015593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.492274294613209, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.571663292019745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6401640073036291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47164715552842307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2489467070159446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24722828627476007, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.839279231487319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14000244132745587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.461066292413106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3350055283268516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.060386522835741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.28029807048882993, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18006116205015593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14513736354370121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6911857076262695, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0426852532791884, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9197579587056253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20168628838953154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1980855102607382, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.239238399842059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.536518134025145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07046402289820003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.571663292019745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15781347732737838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3350055283268516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881906711893445, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2489467070159446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.869347609076857, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6270977927877831, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5732993902541018, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32968000975738965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.568335438723886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8439076289134815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.010215695459331993, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6087664322003923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26252342266574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1070357355247737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45575949499944834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6274491409731702, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23778498889449096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3098081189198116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4070649412090113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02416153193571774, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9767004216054045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26252342266574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.149736313878872, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45575949499944834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14513736354370121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5655213711825549, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2438216030809013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4070649412090113, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20168628838953154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8198782858028033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26252342266574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1016539915227663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07736296617890481, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.14513736354370121, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3098081189198116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0068724116749483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15781347732737838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2218257312714862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26252342266574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3138502266853889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044572090873421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29475951083304364, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7318034846772392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0068724116749483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0592257397332128, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2218257312714862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.868913036122325, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044572090873421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8110569745580472, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4502369644744786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2218257312714862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.64517855970583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4818138991321361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.155241009787495, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4228998605878606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.359799049973199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47164715552842307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.902002385323735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6938584537262282, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6687331838572212, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.43768501875387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5060620117289754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1838755075462415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39598885366013103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2988339436591216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8198782858028033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.26927762390834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.569868173782274, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.518859975320755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.13489048200308557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1042097294257482, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9197579587056253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4435806787997775, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9823235366675966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.45575949499944834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.47716125463972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.571663292019745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6387283727988488, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8198782858028033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5602501787640147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9672802684094368, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6472781365867482, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044572090873421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0068724116749483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4502369644744786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8955325881955383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3609163312786334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1314477528650286, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1590686812977815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.753887058867427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14000244132745587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.359799049973199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47164715552842307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.902002385323735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.43071082355483, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.098266570053674, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8815199259189737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.43768501875387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2720092744942004, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.696756877904097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8474119341718549, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30798435251905265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.24109615681917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.04890218031872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.425876429689597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07371035837185608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.6156713039840893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.40792446331088555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9712961556563566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1718948332938272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.568335438723886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8439076289134815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.028746438078077752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08216751797606947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.378002888792849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7028136825677562, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4042467617607028, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37160501160165366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.24109615681917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32968000975738965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.568335438723886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8439076289134815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.028746438078077752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7206444411639389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7832482588439305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6130255678421928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8132939434320903, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.187546860944072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0285773566229754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.359799049973199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47164715552842307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.902002385323735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1298998885077522, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.740913859050592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0285773566229754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.9197579587056253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30798435251905265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.673631650209639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.514685118981188, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.24109615681917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4677856103881078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.425465699507674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.571663292019745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15781347732737838, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03638424759138892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.555733379722261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.888720067324102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.330235732924199, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044572090873421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09031297834351432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39598885366013103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2218257312714862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.24109615681917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32968000975738965, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.568335438723886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2589775628659479, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5016586369396377, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08216751797606947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3422449811263903, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1070357355247737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18006116205015593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.922037989498614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2063437126143677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.568335438723886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8439076289134815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.028746438078077752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13868622507762057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.378002888792849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1070357355247737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0466855820857714, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.518859975320755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.920294682852154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.005056935042833777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45920644452404186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3350055283268516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.044572090873421, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.0068724116749483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4502369644744786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2218257312714862, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.3609163312786334, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18006116205015593, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.109484947347326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4164025006851524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0248523139423082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.845428235530286, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.47164715552842307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.871871531568582, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.040169771915057, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.461066292413106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45920644452404186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3350055283268516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.060386522835741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2489467070159446, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0838031992798514, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1590686812977815, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.43768501875387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14000244132745587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.27951587932700805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.359799049973199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8590114369469073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30798435251905265, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.805215237803949, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2533192969769984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7289219073891977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9648497692416673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.040536134532582, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43391402589057404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.200459963261664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14430105805950644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3716698223535986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.329742124868363, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3453684248193696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30014818668440496, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.551965182667237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7289219073891977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8218052237509281, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2778123257426452, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7289219073891977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9648497692416673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.083609937612691, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7249447531836088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.263685768803132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3456683886647768, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.025027774098162814, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.358805045409855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08093041382694582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43391402589057404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1877932601897296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0524680392735928, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2307568943867298, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3505203210556259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2767563512061404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9140547598889827, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1805491596685298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.108854256289129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20022820803388308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.678389128884143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.263685768803132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7664264644661168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11690186605401642, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.029399844037436312, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.545616092596116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7209631645524182, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3367808857539347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.190731794138566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.572295629736957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8983987557416404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1877932601897296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.249271672086497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175868625105004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2767563512061404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23940504973550378, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.358805045409855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43391402589057404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.3511615095546783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.923479142612651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7895986233660711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11282220114131936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.156922966438194, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.651590860830899, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08093041382694582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3009836324359507, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.4643689355107163, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.249271672086497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6410489364154284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5605829830826488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0029995034557654954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6201584059063727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.3745771694280577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2361894574231793, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3453684248193696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2167583480695834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.513421010823708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08093041382694582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.678389128884143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1877932601897296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2591397530067068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.374243510402824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.545616092596116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8636066224515142, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30384544812795483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3564698306622525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9318786500818561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9846108138873952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1877932601897296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0082952841624684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12757685859370738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.88102712327875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.358805045409855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6169112863757404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.8767307562565474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.923479142612651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6876617461202164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5792584958365712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3453684248193696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.011461028489955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7289219073891977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8596895986458164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1805491596685298, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.513421010823708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.44380479665891726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.678389128884143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5674009998853566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4963940469691809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.374243510402824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.26492810820909823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.545616092596116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.883802027429539, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47226915020797167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3564698306622525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5445515120457252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8988192067770311, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1877932601897296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.886174422300007, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04342823450501221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2767563512061404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.513421010823708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8025045666189818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.6454524551258656, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9302056085185721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5605829830826488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2202142765065433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8201899946717524, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.358805045409855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.158314448023235, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2533192969769984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7289219073891977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1901547104073735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0439158306999112, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08974354384537114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.358805045409855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2283948331045833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.200459963261664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3994361319773145, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6098093935809872, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11282220114131936, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3453684248193696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47226915020797167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.6154816725201675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9318786500818561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7572559724326324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1877932601897296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9561677742293173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12757685859370738, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4853593174758424, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3453684248193696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0662381932047968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.358805045409855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12882049647547206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.801004310833366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.21511433789928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14430105805950644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6597940915089239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11019053136998491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.224636737820781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.893487074240092, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7141697293801189, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.801004310833366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.200459963261664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5711875344829958, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.374243510402824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.396373401998161, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2202142765065433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47226915020797167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3564698306622525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2533192969769984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.249271672086497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04342823450501221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.937838583027533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8025045666189818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.200459963261664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7289219073891977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5605829830826488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2498066892767168, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7513831671582625, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3367808857539347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3564698306622525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08093041382694582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.022061539574879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0644526826784502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.249271672086497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5133846893504284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2767563512061404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47226915020797167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3564698306622525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.572295629736957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1877932601897296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.249271672086497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3199893366701477, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2767563512061404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5336892772571563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.513421010823708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20022820803388308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.678389128884143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7247048364622883, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14430105805950644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.374243510402824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11019053136998491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.545616092596116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8636066224515142, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3367808857539347, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3564698306622525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.43391402589057404, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.200459963261664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.272402246724237, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175868625105004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2767563512061404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4784764699779978, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.4969322199886306, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7289219073891977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2347822451473054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5917262331442954, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.0414680837496295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7289219073891977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3814240514219436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.941528168165823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47961709665742147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.263685768803132, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6597940915089239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.28871740366539367, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9696303403514843, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3615920895521483, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.29949583101746197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.676856255043116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.572295629736957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.9846108138873952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.289969210872682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.249271672086497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15553095800563554, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2767563512061404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.447239919092143, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.479530337558306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5550735709126315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12882049647547206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.741955257266298, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14430105805950644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7289219073891977, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2202142765065433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8636066224515142, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.513421010823708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12882049647547206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.801004310833366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.200459963261664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14430105805950644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6566408448572534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11019053136998491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8133910654513645, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8636066224515142, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.513421010823708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12882049647547206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.801004310833366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.591036855075995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7306691498794765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7984997853668205, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.11019053136998491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2202142765065433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8636066224515142, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3564698306622525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.572295629736957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.200459963261664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.923479142612651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6597940915089239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3453684248193696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6107913441757188, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.513421010823708, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8025045666189818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.801004310833366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.200459963261664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14430105805950644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9302056085185721, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5605829830826488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4787460493773743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8636066224515142, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47226915020797167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3564698306622525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5909031297177064, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4951442948599416, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1877932601897296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.666006711866898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.04342823450501221, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5605829830826488, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4787460493773743, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35573098987209717, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.796528258111767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3148183457917626, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12882049647547206, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.14682224027489, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.200459963261664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14430105805950644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.374243510402824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.589993577410576, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2202142765065433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8636066224515142, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3234008370666088, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.200459963261664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.923479142612651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8649670370068451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07976804956642247, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.605340085628057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35605802683949395, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.557189713327344, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40611696975671396, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4756517707976617, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2533192969769984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.923479142612651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6597940915089239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7724194824956723, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3453684248193696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11066053476186771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.6154816725201675, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9318786500818561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2283948331045833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.5933918921616783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.923479142612651, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.058295233721295914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5792584958365712, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8569061625319854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7487244075969466, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.3564698306622525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03674032215997477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.330273571417771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1877932601897296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.249271672086497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7175868625105004, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.123458776120792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2767563512061404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0397355306989715, enabled: true}
species:
  - id: 0
    best_fitness: 23.583224123292567
    last_improved: 81
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9923
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.25119823123156243, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.753887058867427, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.678428516580472, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -2.359799049973199, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.0269584964273899, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.7211771566122065, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.457931443171047, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.049389830650591, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
champion:
  fitness: 23.583224123292567
  generation: 72
  genome:
    id: 7275
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7045895784529523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.24109615681917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4155390359336557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6195794096080185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.461066292413106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.45920644452404186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3350055283268516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.060386522835741, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.742692093787016, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961321141110611, enabled: true}
history:
  - [0, 0.6878651484958556, 0.0068786514849585555, 0.06844171811768554, 0, 66, 1, 6, 10, 0]
  - [1, 5.710736051826758, 0.2291060270852466, 0.9474701398078049, 0, 173, 1, 6, 10, 0]
  - [2, 7.172327961092117, 0.5527644890205284, 1.3526935504703483, 0, 203, 1, 6, 10, 0]
  - [3, 11.144528070976921, 1.0304114292364843, 1.9881001257465964, 0, 309, 1, 6, 10, 0]
  - [4, 11.144528070976921, 1.4271947088308594, 2.262439609691931, 0, 400, 1, 6, 10, 0]
  - [5, 11.144528070976921, 2.154311448046986, 2.8194994608567945, 0, 500, 1, 6, 10, 0]
  - [6, 11.144528070976921, 2.314876552213228, 2.8849464387477557, 0, 600, 2, 6, 10, 0]
  - [7, 12.357608883874477, 2.690577481380342, 3.383573686081971, 0, 732, 1, 6, 10.01, 0.01]
  - [8, 12.357608883874477, 2.236511276981819, 3.118491488952218, 0, 800, 2, 6, 10, 0]
  - [9, 12.357608883874477, 2.575245630049049, 3.1272616668635282, 0, 900, 1, 6, 10, 0]
  - [10, 13.040000697087839, 2.4333862927145646, 3.202066900496685, 0, 1043, 2, 6, 10, 0]
  - [11, 13.201523749625162, 2.553043600890505, 3.246991490487614, 0, 1192, 3, 6, 10, 0]
  - [12, 13.201523749625162, 1.7345359723389706, 2.692212612748736, 0, 1200, 2, 6, 10, 0]
  - [13, 13.201523749625162, 1.8752959794348119, 2.66615814740896, 0, 1300, 2, 6, 10, 0]
  - [14, 15.373615771219843, 3.3870249731180087, 3.6319847195463897, 0, 1433, 2, 6, 10, 0]
  - [15, 15.373615771219843, 2.994223259221871, 3.644448602138073, 0, 1539, 2, 6, 10.01, 0.01]
  - [16, 15.373615771219843, 2.635029027497705, 3.1134716222155814, 0, 1600, 3, 6, 10, 0]
  - [17, 15.373615771219843, 2.3233081813104466, 3.022355545551715, 0, 1700, 3, 6, 10, 0]
  - [18, 15.373615771219843, 2.048318596890317, 2.4639803981926587, 0, 1800, 2, 6, 10, 0]
  - [19, 15.373615771219843, 2.0134252830815056, 2.5745866207568127, 0, 1900, 2, 6, 10, 0]
  - [20, 18.213211023283055, 3.145693032229112, 3.454729509772964, 0, 2081, 2, 6, 10.01, 0.01]
  - [21, 18.213211023283055, 2.5149441334392453, 3.1282073886577986, 0, 2100, 2, 6, 10, 0]
  - [22, 18.213211023283055, 2.554011985675128, 2.7111826294542367, 0, 2200, 2, 6, 10.01, 0.01]
  - [23, 18.213211023283055, 2.631886825197022, 2.806768196149754, 0, 2300, 2, 6, 10.03, 0.04]
  - [24, 18.213211023283055, 2.599527071810174, 3.1293175662294885, 0, 2445, 2, 6, 9.99, 0.03]
  - [25, 18.213211023283055, 2.376018964354512, 2.785498537910343, 0, 2500, 2, 6, 10, 0.04]
  - [26, 18.213211023283055, 1.7789896325726553, 2.3477954820129727, 0, 2600, 3, 6, 10.03, 0.05]
  - [27, 18.213211023283055, 2.1852854074656958, 2.8531570984724737, 0, 2725, 2, 6, 9.96, 0]
  - [28, 18.213211023283055, 2.168608315531207, 2.6257621063839625, 0, 2853, 2, 6, 9.93, 0]
  - [29, 18.213211023283055, 2.472622474100536, 3.3784818421030183, 0, 2950, 3, 6, 9.98, 0]
  - [30, 18.213211023283055, 2.4021149595813807, 3.2244612080455233, 0, 3000, 4, 6, 10, 0]
  - [31, 18.213211023283055, 2.6447327554805367, 3.255816996732391, 0, 3123, 3, 6, 10, 0]
  - [32, 18.213211023283055, 3.1016846238658387, 3.4664703683308384, 0, 3200, 3, 6, 10, 0]
  - [33, 18.213211023283055, 2.354602376858637, 3.2600533460462575, 0, 3300, 3, 6, 10, 0]
  - [34, 18.213211023283055, 2.3382007962299194, 3.1730832695426963, 0, 3400, 3, 6, 10, 0]
  - [35, 18.213211023283055, 2.0157541620601407, 2.9703442007678458, 0, 3500, 4, 6, 10, 0]
  - [36, 18.213211023283055, 2.0431793087687247, 2.8888642749340905, 0, 3633, 3, 6, 10, 0]
  - [37, 18.213211023283055, 2.1383137739985782, 2.7877586120283633, 0, 3700, 2, 6, 10, 0]
  - [38, 18.213211023283055, 1.908787752325679, 3.1053649470121423, 0, 3800, 1, 6, 10, 0]
  - [39, 18.213211023283055, 1.769497365605772, 2.6387623237839217, 0, 3900, 1, 6, 10, 0]
  - [40, 18.213211023283055, 2.0319721670585182, 2.9805126991077557, 0, 4000, 1, 6, 10, 0]
  - [41, 18.213211023283055, 2.1562930089241625, 2.838973475700622, 0, 4100, 1, 6, 10, 0]
  - [42, 18.213211023283055, 2.4018036238036298, 3.2810962650233035, 0, 4200, 1, 6, 10, 0]
  - [43, 18.213211023283055, 2.2093306669042665, 3.0379465888512316, 0, 4300, 1, 6, 10, 0]
  - [44, 18.213211023283055, 2.414779507834802, 2.8845905077523106, 0, 4400, 1, 6, 10, 0]
  - [45, 18.213211023283055, 2.2785940371387903, 2.946090405779717, 0, 4500, 1, 6, 10, 0]
  - [46, 18.213211023283055, 2.6220301813489346, 3.102649225957644, 0, 4600, 2, 6, 10, 0]
  - [47, 18.213211023283055, 2.7388798521686586, 2.9243934206958113, 0, 4700, 1, 6, 10, 0]
  - [48, 18.213211023283055, 2.5951686493630364, 2.9726383311994833, 0, 4800, 1, 6, 10.01, 0.01]
  - [49, 18.213211023283055, 2.2616171731230144, 2.9072165287442715, 0, 4900, 1, 6, 10, 0]
  - [50, 18.213211023283055, 2.1597150614203278, 2.8830488164063564, 0, 5000, 1, 6, 10, 0]
  - [51, 18.213211023283055, 2.5553209674416393, 3.1084078977371594, 0, 5100, 1, 6, 10, 0]
  - [52, 18.213211023283055, 2.5175893184222016, 3.3191830437972105, 0, 5200, 2, 6, 10, 0]
  - [53, 18.213211023283055, 2.386370150721545, 2.891494814707261, 0, 5300, 2, 6, 10, 0]
  - [54, 18.213211023283055, 2.637992865024096, 3.1727798484445944, 0, 5400, 2, 6, 10, 0]
  - [55, 18.213211023283055, 2.145647287796043, 2.642398325424376, 0, 5500, 3, 6, 10, 0]
  - [56, 18.213211023283055, 2.1522058261394834, 2.621174861547926, 0, 5600, 3, 6, 10, 0]
  - [57, 18.213211023283055, 3.0273193272615395, 3.5105848718859156, 0, 5700, 3, 6, 10, 0]
  - [58, 18.213211023283055, 2.7726046496251127, 3.2278668098914234, 0, 5800, 2, 6, 10, 0]
  - [59, 18.213211023283055, 1.8032533263282062, 2.863065818362129, 0, 5900, 2, 6, 10, 0]
  - [60, 18.213211023283055, 2.0171168058554656, 2.683697892033512, 0, 6000, 2, 6, 10.01, 0.01]
  - [61, 21.832478553977968, 1.9334363660739355, 3.3045665970300933, 0, 6159, 2, 6, 10, 0]
  - [62, 21.832478553977968, 2.121741357303596, 3.1313113959513066, 0, 6200, 2, 6, 10, 0]
  - [63, 22.590256621145084, 2.6910193990380953, 3.9204683813985803, 0, 6304, 4, 6, 10, 0]
  - [64, 23.57350082023447, 4.628273579592583, 6.011837827697854, 0, 6435, 2, 6, 10, 0]
  - [65, 23.57350082023447, 3.891580107275725, 5.459497321731621, 0, 6500, 4, 6, 10.01, 0.01]
  - [66, 23.57350082023447, 4.250076307809917, 6.371068257719158, 0, 6633, 3, 6, 10, 0]
  - [67, 23.57350082023447, 2.5304996134221596, 4.54884159493312, 0, 6768, 3, 6, 10, 0]
  - [68, 23.57350082023447, 2.5009147666933402, 4.131549759751198, 0, 6800, 3, 6, 10, 0]
  - [69, 23.57350082023447, 3.2945246857387063, 4.446528889249937, 0, 6951, 4, 6, 10, 0]
  - [70, 23.57350082023447, 3.620261380626253, 4.26548191231113, 0, 7014, 3, 6, 10, 0]
  - [71, 23.57350082023447, 2.87689832448136, 3.7716761461785557, 0, 7145, 3, 6, 10, 0]
  - [72, 23.583224123292567, 4.107127268821986, 6.8464206157070535, 0, 7275, 3, 6, 10, 0]
  - [73, 23.583224123292567, 3.647979937692847, 5.497029554135738, 0, 7332, 2, 6, 10, 0]
  - [74, 23.583224123292567, 3.7696203523959797, 4.713712599477304, 0, 7442, 2, 6, 10, 0]
  - [75, 23.583224123292567, 3.442281489588828, 4.833534213496887, 0, 7549, 2, 6, 10, 0]
  - [76, 23.583224123292567, 3.744198897845062, 5.041528673177855, 0, 7649, 2, 6, 10, 0]
  - [77, 23.583224123292567, 4.0180724302504185, 5.9493641505945725, 0, 7744, 2, 6, 10, 0]
  - [78, 23.583224123292567, 4.023331253534383, 5.890366363941989, 0, 7835, 2, 6, 10, 0]
  - [79, 23.583224123292567, 4.219043798432588, 5.847289886698646, 0, 7934, 2, 6, 10, 0]
  - [80, 23.583224123292567, 3.7970383516194226, 5.959964970213104, 0, 8000, 2, 6, 10, 0]
  - [81, 23.583224123292567, 4.944137534778691, 7.002820272644555, 0, 8100, 1, 6, 10, 0]
  - [82, 23.583224123292567, 4.1812944935985294, 6.219302478681407, 0, 8200, 1, 6, 10, 0]
  - [83, 23.583224123292567, 3.6821006294617598, 6.0498482316928195, 0, 8300, 1, 6, 10.01, 0.01]
  - [84, 23.583224123292567, 4.5356967704395785, 6.637015263565609, 0, 8400, 1, 6, 10, 0]
  - [85, 23.583224123292567, 5.340878142109196, 6.937802896007748, 0, 8500, 1, 6, 10, 0]
  - [86, 23.583224123292567, 3.5199485022953496, 5.846746066287904, 0, 8600, 1, 6, 10, 0]
  - [87, 23.583224123292567, 3.9123072662106444, 5.647016328673372, 0, 8700, 1, 6, 10, 0]
  - [88, 23.583224123292567, 2.9130048295710287, 5.12712116600608, 0, 8800, 1, 6, 10, 0]
  - [89, 23.583224123292567, 3.2297899546318622, 5.273278986891152, 0, 8900, 2, 6, 10, 0]
  - [90, 23.583224123292567, 2.8225906523920856, 4.635791467898692, 0, 9000, 2, 6, 10, 0]
  - [91, 23.583224123292567, 3.112926105794574, 4.5381451100457895, 0, 9100, 2, 6, 10, 0]
  - [92, 23.583224123292567, 2.6931023808274563, 4.448595190994105, 0, 9200, 2, 6, 10, 0]
  - [93, 23.583224123292567, 1.8106288295592572, 2.965037243728107, 0, 9300, 3, 6, 10, 0]
  - [94, 23.583224123292567, 2.8815611653013993, 3.5918486089914436, 0, 9400, 2, 6, 10, 0]
  - [95, 23.583224123292567, 2.200629793311324, 3.188274368572846, 0, 9500, 1, 6, 10, 0]
  - [96, 23.583224123292567, 2.779791081503567, 3.5555825405893295, 0, 9600, 2, 6, 10, 0]
  - [97, 23.583224123292567, 2.173459759665144, 3.2708476704317717, 0, 9700, 2, 6, 10, 0]
  - [98, 23.583224123292567, 2.334644423606066, 3.330757027040753, 0, 9800, 2, 6, 10, 0]
  - [99, 23.583224123292567, 2.0713759531169034, 3.281424107105973, 0, 9900, 2, 6, 10, 0]
# checksum 023fc7899667b18b
