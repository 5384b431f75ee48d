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

rng: 2487929848620329578 8434746083535524943 14325571328709053011 9500854184777009957 18255170713442376968 14523176730302946376 16100567799278520116 18246028179497198157 14910546018438760012 3454647807187760592 8440346565546324439 5265121824658044346 3961311272992969700 1689902657149706789 5776008450862451088 11071843005306608268 8737825670284874402 10618265028845770443 8825397956732696208 8979217839829625330 14814516743765817583 6325184087095481086 12266290939726840481 4641460218534528267 416188519363908595 14599324169006427513 14819109704467150506 12492023724262401242 1494322020166684373 5213807927537805542 12770870118237491570 2501467944834208410 11047725476085361679 7653554793314676460 10509424105963649273 16514031702419926429 17030919193366102587 11347257365334945674 12786713933536543569 10597525018362723679 4969493231046648429 17205147542880223416 7672428733970536088 17245825564650481444 10934600200973226437 11536161210959585063 9160512050054500909 6002755805424890035 8245278537908991376 4871889329085089169 644306672963750929 15872189848730668201 14409342834785510471 2111577252766013136 1909612788144298164 9362703800281450200 71932425850176751 9311126612826260089 3497900437720442867 6276757769729279201 8548427569720881041 4199114783525858822 1499018395419820115 8731282729816175553 255452283660495908 15046925328951849573 15028350093540483446 15506613181612655806 2853425091455206867 15525829836993527765 14399761987152303328 118088435496297239 4328082749563614703 11356155495651507718 7994349230376494105 14002592719484189518 8646776600471510136 10462106847850621167 5890829690124675708 17434931994779132221 3488965366267463813 6140397911947972451 6261046494439193881 699089406947163500 13633101461452955240 6181032858648807815 14087168435980002717 15057497203507114545 8735512622219957285 4682373657933342768 3081488668036017453 6071374334567103708 11220720732643747812 2562636163449433916 8449118938794355104 7041918537831610049 13946700160868584668 6561398361292959769 11656189287855563699 10982658540034627332 2085962040001167228 13454052766695444028 5237700895801251440 17896420366587141575 1235756565846976620 2466878537230644865 4248561615388800970 13492354607878701067 4302427826391716522 7894684354043672781 4952250350999428797 774854482100991559 8010044093633585788 12203838145477234578 15094705871852564620 10424256293174726599 15359120272507883255 15477745222745602206 17207318887742107202 6309940800194284868 2542347481932161506 8245049458228996502 2889028641051846421 1071154406657538260 1376309796847115636 14352827174827837571 6660831563715817460 11566812573587352602 10830411720046165622 7661014245296791637 1141178285682952400 18443889293680085613 1160726121710665319 10000406446786977370 2643209811226214710 9788553885835936103 12905696929595252091 7780663061402469676 8248931354896336971 6096666334932400471 7818284824171608264 9306711513689234849 12387617010761275376 11507108317423314986 7670197834775696851 6121517634377239784 7637435868058428318 18235097045853798641 8657752300875578526 7196690756140695059 13025948498229486270 14926610930339734788 5733291955134219306 13778884386051741486 5199805432413781631 12804801475568360954 8228692756883432098 18254685100264023821 1232796049092595624 7465723631258936078 11468006354015733815 2530782158723950407 2751097465016162248 2816289539410955796 8982962939951397866 2445027833664731155 10022638970407523751 15619103385262546964 16955312635354490382 12836125114156221006 14497376773219069724 14829100013396777481 3555654612751867166 11776231318125467408 842187577397265409 3843291386854992564 16038571171364850539 893775699389402758 7294880461798437273 2698391805825670454 3394769260324440195 7500422752379907693 3139701490967912493 17432724099689647103 7210777905856765471 924022276413064793 4630962875606796499 10408764713169628133 9227156301156099713 12384834066097481943 129094817479945927 13892640535288414396 1494761623770833139 16735870318218981741 11943852465382852267 9389361999256721922 5291189001457736614 12482892781433204073 2009775731687143582 16253775933133263184 5467432808299049797 2774987551735627294 6218900714916714510 2116542393994209143 1813297352957136019 5596859076978015037 11448530440218490617 3857809726527323443 6055164476450553783 16824003571362324901 11735550084902231217 11314595675730586218 13947341671180108401 13249901615624462906 16352092827792538014 130477761894187303 10175063865612815627 16558081707555935481 4550050714073809149 1266557894906298748 8472288297294349549 5211911897127333520 1563847663143888021 15283565415823997548 3197512759322349277 16626567785885059295 12632922712704883066 15100548722299982857 4523038509174392997 1675868399090303825 5388029896635222426 6500276701242039563 1911660074680371270 3338374555460188647 3613099552571867754 7931746534281833135 13877065336639326606 11265783435356697860 186291211703139672 16683139821406584942 18101411399341469955 12787294163021729187 778262551215724756 11631091423292741004 9607793504218215376 16494664692437529277 4630365850295605746 10205850560424379476 17113388174989660568 14559390018813019402 6311355261414315202 8023696741181148410 14573883393611657979 7736376621573003871 811037422952462023 12011293100530522039 8589491722658964920 11827296856809158660 7378329296434636589 12419522850586973365 3775716671608427439 7572996824836691876 4585828055797817200 18013266819065446288 15808127427701814829 4985088208801306002 15016879454696675228 2973697249458402406 16738772318010377170 4883288894108162639 16777566609444402090 8335734298988724969 1540450899131253815 4534316028611330175 5267656643680687725 9291649908448465761 16357179874401065454 11603657290509966126 181049809120864456 14850435813291655618 7744650469300600832 12737343613041807171 9158401110967470632 1103226042872497554 17711478338862305449 466923765539736831 15736367779887170057 7102617791783130306 7845021646230014791 15155737120570194079 3497178460307126063 3591085719353784995 885633898353188159 13555802139773710159 913368182383916626 3737436503147815060 18390663701490107048 13933016852888706678 12316778751628694648 7967098398359767658 3226008570710934036 12636900500502652882 499576058154252493 8418475193478411631 17714415994470076719 12741512201769634850 15358275010835371839 14804563215684985864 14335180621440214908 6144857789752298229 17079063605214319439 11017927041942800591 154
next_genome_id: 10100
next_species_id: 198
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 16, 34], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 15, 32], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 14, 30], [9, 6, 21], [10, 6, 23], [11, 5, 25], [12, 6, 27], [13, 8, 29], [14, 7, 31], [15, 7, 33], [16, 8, 35]]
  splits: [[0, 6, 10], [0, 8, 16], [1, 6, 12], [1, 8, 13], [2, 5, 11], [3, 7, 15], [4, 6, 9], [4, 7, 14]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4374650859667625, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.48913228528413566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.286837218690109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7847957392983284, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.398467858551744, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0530269956479494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7250478470374384, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14838091227269598, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.767957926890331, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04767876590255512, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4511877096443029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4144121380157548, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3697175054950828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4796518851342872, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3184499294467569, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6992782865640654, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8291031098677176, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.348458507072282, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.652671951019254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15155546832117395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20078046868831323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.442001933638877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04365088397361855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4947481392038322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03065428163556455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.238386516433567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7022573067767204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14185458513706106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7096507917736552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.073959349097582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00999815922552555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.056984582330674216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6455110457890276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1194145989150421, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4067378588925532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6204521344275161, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.7478509513620715, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1089172496134703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4037911598954158, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0598539199560106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.068623458575959, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5681016646616153, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7021079808197902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2886562524906393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9301206252584645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.434074972292476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7426467569862969, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9144714661424096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06281429519903872, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8422372029304138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25908869125240974, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6602225949028516, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23846602220563473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6488260749114478, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24032448179596844, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.939069883747122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.133837787262491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6074128898849203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5026037663993637, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4039144864113986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.131292598581406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6489548979347052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5119533638500586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3180871193772288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.19188727410548273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2697366463919545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2390809445564823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.008279590047015, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13643039736070894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9691176032033011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3005845492960569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.426065802539526, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.37894317726616406, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2507406006581326, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3202823968531645, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.192436590847314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4083783004479116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4255203850119089, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5882786458238886, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33222788348717747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4952626647266505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04349664519650442, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1519798503647731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3847509337037787, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3886147357397151, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6121820414315098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9425963945906546, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6184669882459317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.32739637067964766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1438337496693734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3112241372280128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04563983610230715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13046088997334762, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4952626647266505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6145374332097147, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8422983536614561, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7868252917422172, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.123812645461879, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.34479749439188434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3877126895775933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.795100031162686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3650889952509938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15155546832117395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1954946455734099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.442001933638877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5730427365577226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34407421625140233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4431826305790612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4067378588925532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3630816339218648, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1089172496134703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.44548025337220903, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02226039903494159, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.34220676282815143, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0115733203099224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9718283457777916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.24263094385243905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.48874597981637535, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8422372029304138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3723581092631132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7178747752904981, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5298860531626297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36808283336135855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8311355052925586, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.939069883747122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3049649792899822, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.16467687683749954, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.22339252399516252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2872557026935474, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003985059834521715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22558916496777992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2697366463919545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2199965047159007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5457136275154572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17977219472790254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9691176032033011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.231198597284104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7088406765496083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1402000708358354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.421282980880894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4030733451028088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.326273207686901, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9673920724259135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092981422258522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9638092406348242, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47380657120753433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.13756079545888733, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7130066676110927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0749820977084623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.26289192720762955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.078293072453094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5702257806358284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.6791580328158626, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24982559437517748, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0063782622709874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12344831299848114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7129303117078137, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3840488520770724, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7493276624658333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7295019952587676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.865650685557453, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8514514697382751, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5627901022545845, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6489548979347052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16119649830401817, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48033989836368296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9667030568678338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.575121386239876, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2734256944437441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3738223326314982, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4312624699101185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03065428163556455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139137439137373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17190440700997572, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7088406765496083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5596541366358887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7205174609500771, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2507406006581326, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.00229529160382, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09342364250951785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4083783004479116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19098939337676676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.23713549357810326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5129474604736122, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17977219472790254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7295019952587676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8051163311016205, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.421282980880894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6121820414315098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5868409976777317, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3105791541965686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04216592248805762, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4083783004479116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7564673402271508, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7031560772813827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.553193671754971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38477225004539317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.201278408119462, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.882172683785711, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.340657859611233, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5868409976777317, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.240681747627086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14415759912547266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5827629018231586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.347812364941754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9087965185566718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705044774415371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2734256944437441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8860563995592017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03065428163556455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6296243268987034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4498779685504684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12904594181685014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9114524251340308, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0220802501177193, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.002050050409847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6983548976574588, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43150884472465795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0926455614613877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8393815710083117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3112241372280128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0456229819445853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04563983610230715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.01673320973139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3570775227409806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3475124914194099, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36198645404977636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24855604840444712, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9127686935470909, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0299471793615629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9170006882929362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3964935474137101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04551426169346762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092981422258522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8255072737464496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5634310561408157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.286837218690109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7130066676110927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8803912939055617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5154250221448635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.22437392885913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4511141913443007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6203639066216147, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9975607343205608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.068623458575959, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0578018676426049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.38279429746687926, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9855164410244823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8835474024995822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8007125514365945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2992589762315305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.105587615776408, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9883581130812897, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41745227203351476, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8379346600483173, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15812531679694028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7574429464404875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7452297934176687, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8007125514365945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6088327617436293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37270890706802784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9708918426157822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2616235401315246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2836350846408773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7660070700248438, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.875244166362827, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.078337841419546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21441411274530503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48033989836368296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705044774415371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2734256944437441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5900982468045302, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41487082471839115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139137439137373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12904594181685014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4764629143708663, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6229202158089708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7096507917736552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.001995849685089368, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6993611853038817, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9673920724259135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1396721579389945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.33265439872553815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7130066676110927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4339022337235132, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.746236161711517, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2177387408260305, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.131292598581406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39503346024562047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4083783004479116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3180871193772288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6324032299355817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1304085622311086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6933774024147025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04349664519650442, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8403062735981317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.328109157415907, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.882172683785711, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2507406006581326, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.816950718071801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15155546832117395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2319860458205274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.442001933638877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.056984582330674216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4947481392038322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4431826305790612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1490002651770752, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.238386516433567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1089172496134703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0538293705041468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.687027297843507, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.077218416185806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.926011107816231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.004997953871243799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3813987379255491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.154505163950988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2185149465809193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5730943650136344, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.477075602727614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11600110858873099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.43670348543836063, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.047524279059481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2071350936347955, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17582337057967123, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5642754274338196, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15812531679694028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2161261967380628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27140766206747535, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2280628227645716, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6436994109624643, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7943923350683852, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8007125514365945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29739872620970964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.20529131920188692, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.553193671754971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4515609792116799, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.450952155801928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0160521378529777, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2836350846408773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6917582702860071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9324106872522004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.047547514656214124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3650889952509938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5523405583499964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.056984582330674216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8007125514365945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9807241894958847, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4067378588925532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9966317709022622, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6299063161981727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1089172496134703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6048150907290439, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0419120070956627, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6917582702860071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2926076857682243, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3726402753372384, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.114638477808738, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0192364459642342, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40429207572979553, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6324032299355817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8017295235211952, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7031560772813827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.176051701006338, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4067378588925532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04349664519650442, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1089172496134703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8418017939049827, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5609473435796817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8750383391504752, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5868409976777317, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.4039144864113986, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.131292598581406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6489548979347052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1070163031202018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003985059834521715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22558916496777992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2697366463919545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2199965047159007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.243884443391631, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17977219472790254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7295019952587676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.421282980880894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.68517368233074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.016626648923056875, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3477903322218152, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2161261967380628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0769574709904, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9855164410244823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2712372081138699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0848968098637113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3095709408135462, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41383527440895596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37270890706802784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.553193671754971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.382811050888353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38477225004539317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6791924058062666, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6917582702860071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9324106872522004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4026026014651605, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003985059834521715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22044788574351332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4511877096443029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3238629802701782, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17977219472790254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7295019952587676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2380027548928378, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7935941585620634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0233816089047507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0143914428065628, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0132366643122936, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0988424525882452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.089394005118736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.174016108764405, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003985059834521715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7284652273390863, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9913618426228856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1194145989150421, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5497459941434927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6513636874580708, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5386530579920644, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6585302627776657, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0198307712720032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.169194463036229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18685870558765083, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8871681565245935, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4223502845915925, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39623104683408816, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9265065426420869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36920354171280184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2622625933269357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9248021211182296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4076063753473139, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5143215256811833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.367394860416806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9087965185566718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2935392259771216, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04365088397361855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4947481392038322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9815520658206718, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11478890880084414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8355304095319736, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5143386374906238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.36284420483831503, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.890234754447164, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6904383960889756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.4672104008991522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4142531848559847, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3378431701207814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06213390774495714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9103765368408376, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.590262953402276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5143386374906238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12556802043153303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.47403792678739387, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.210341501791215, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.652671951019254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4836687314206205, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7780136344141073, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2143290971157117, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.790374598723273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6296243268987034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5143386374906238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7442367438958977, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5054738581193905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0535605454203543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0794434460370965, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3650889952509938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00999815922552555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9855164410244823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.056984582330674216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4432877880947088, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3358043453909385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08347692959845104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37270890706802784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7901932178759311, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.225044831628328, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38477225004539317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8069367169613563, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5609473435796817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0538293705041468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.875922751407347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04034373842112249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2655800519158117, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092981422258522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8255072737464496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28071585380960473, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4628696103476375, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.477075602727614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11600110858873099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.23275305635795, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5702257806358284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8140221654237529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03174994223858241, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.816950718071801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42420638428265633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2319860458205274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40203901314781304, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06183929706013144, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2199965047159007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4545352938003636, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21009262570109893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.238386516433567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7022573067767204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14185458513706106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7610001846768832, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.068623458575959, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2827736367360574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7021079808197902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8119258560469098, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2992589762315305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9301206252584645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8598349567788891, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7882738834973164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7426467569862969, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1218344890892196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.068623458575959, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.415589398568607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1226264131896748, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7021079808197902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2490472004260667, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20229510397121545, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9937939173093358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5173778546626993, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3726402753372384, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1532377580472566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3964935474137101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.053710596092404084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.12494659193886215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7910116502333606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08780248777794616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24804947527361323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.411567909730019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0691602184711664, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7250478470374384, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.795100031162686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.816950718071801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1438337496693734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3112241372280128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04365088397361855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9543552410403784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19561565975019393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4706946554208733, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4952626647266505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7022573067767204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9654748519298704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7504831188448544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05892054306666017, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8190089939479843, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5297525753879941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8499389408450115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4511877096443029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1471395055582405, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7295019952587676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9768896977001325, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41863169570364167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0233816089047507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4229828298626361, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1102723118749829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.10113072606783713, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2974173005715749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5751916201148566, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4641565187008094, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.5823359676461335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1098410698814467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46232042943720475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.696585420204653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.475825013194883, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8291095979189556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7672291424660727, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2161261967380628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08080197264751332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6111606941351038, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34932195772297736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3697175054950828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9785430802127233, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1782724353667237, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3802843345062537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6964377345788908, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.002050050409847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9145338668140984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43150884472465795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7531863668165921, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2688074356845985, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8432355184822038, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9708918426157822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4389027005814139, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.926531564505467, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6222932835381798, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10278039116367998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1805550279845949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6546629607182942, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3664007210195001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0233816089047507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0198307712720032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6484910600072737, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7480531805697626, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17977219472790254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2668354336524206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.030480493667173, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.472236177096028, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8816461435106564, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.0560903113852227, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7189804493360249, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1974233614378323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6533321002148306, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2992589762315305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.196084652568077, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9301206252584645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9536136563693711, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4303967801421812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0198307712720032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4313181650601714, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.952153482736424, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.087725316938137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2702576821671898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3650889952509938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10125003072158589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.01137465314754138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.514035876842468, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6455110457890276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1089172496134703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3726402753372384, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5595243788872608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3378431701207814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06213390774495714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9087965185566718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49154505706997326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.790374598723273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6296243268987034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1607741119661823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3561057446805032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40743004310562986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.926011107816231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1438337496693734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3813987379255491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4893095791016274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3791183336324717, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4134085743793299, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.477075602727614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11600110858873099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9654748519298704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7504831188448544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5755727330293714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9164428164345897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9874238103240432, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6057965614606413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1321734988850071, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.011455528525768283, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4511877096443029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8860563995592017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03065428163556455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1338930735932975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13651005823532325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.29994449289389835, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.403716325789381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.421282980880894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7096507917736552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2731789726971785, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.0036461845378861213, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.068623458575959, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.361992377319208, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7021079808197902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2992589762315305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9301206252584645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8125708141526635, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2150116255919774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.060901057818292, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.117850683734778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4234037641316892, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8178164744926546, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092981422258522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8255072737464496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0749820977084623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9708918426157822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5702257806358284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.2838979128574537, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9611069800624357, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.41304679122695476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9134864600429391, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003985059834521715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9306336607494773, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9432126098124276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1194145989150421, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17977219472790254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7295019952587676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.421282980880894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5996902498105978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9673920724259135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07558769144947108, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092981422258522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.651487643784895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2215349925175252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8586601955247164, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7130066676110927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0749820977084623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12418416527690311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5702257806358284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0538293705041468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.875922751407347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7371840814805249, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15155546832117395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.004997953871243799, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18172341014328952, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2667398732148972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4947481392038322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9585944554808902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21009262570109893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.238386516433567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11600110858873099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.041262370654624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.047524279059481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.056048835396829394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5755727330293714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03174994223858241, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3561057446805032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8751892795142964, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1438337496693734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6324032299355817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6760528328930406, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13046088997334762, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4952626647266505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.022120121700748847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3581545976534235, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.722435620896513, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5573603418796141, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0161876740947964, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.541904534585816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.131292598581406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6489548979347052, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1573243523089611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15146565724960115, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8255072737464496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2215349925175252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8196041571408269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6933774024147025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.972095555035153, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5214730957740457, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5524370902854436, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9986598382883036, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4582335412351064, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5702257806358284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.68517368233074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2507406006581326, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.088683942575484, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.783461381623427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1053502088232237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16069613993271553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.41272791038638723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9708918426157822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7303921328634335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9673920724259135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8599473252569491, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.237887932265018, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5315332684764154, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8255072737464496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.379945548174419, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7130066676110927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.519540839957005, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.18195963696011686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.15091591152681494, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1796816400755995, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.816950718071801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15155546832117395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7911429756711409, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41262139219471583, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04365088397361855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4947481392038322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19561565975019393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9534934592433155, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21009262570109893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.238386516433567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2724850278975712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3742327428661127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6834837832570013, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8870080698956618, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5274511296225595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7688535789621538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9673920724259135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06213390774495714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9087965185566718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3284308329377693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7485629005954725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.37207405150364403, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6186059946660666, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9370295216598235, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.019458463925301428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5702257806358284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.16200716924868364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3794529486362483, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2669212724227172, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9145338668140984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15155546832117395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.23970852578091845, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.442001933638877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.017884972590180404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19561565975019393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21009262570109893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6027174807193936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3993472223542637, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5143704617683383, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6688274948290343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7013116362612004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2813709200090081, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6455110457890276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0911601738723209, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.23263408908550784, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4067378588925532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.019458463925301428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1089172496134703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1889389323880835, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1899022163358182, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0270863717252994, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5620171799525566, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0240610769709317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7021079808197902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9919736569573523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2992589762315305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9301206252584645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5175062494834184, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7426467569862969, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15812531679694028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.306735030577611, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7172709931390808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0416503105070223, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8835474024995822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4947481392038322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19561565975019393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21009262570109893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3650133600175294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7022573067767204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38477225004539317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14185458513706106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.786141461553286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1053502088232237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4511877096443029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2199965047159007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1194145989150421, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3129957621987381, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43995327728809985, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9708918426157822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.421282980880894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9144714661424096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8422372029304138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3723581092631132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.31658558359826977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8464495169646764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36808283336135855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.939069883747122, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.14329222141730402, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.133837787262491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5026037663993637, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2206138542639875, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.516778281037504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3650889952509938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07688387212220682, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2319860458205274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6381443734515817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04365088397361855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4947481392038322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.966916366937707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4067378588925532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.426981547289876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1454063914761358, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3830727805132044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.020531097737879533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2560476258985307, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3442630744683846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6328307394924081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4663821459189175, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0532779434168151, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4508896370016537, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6656899516358776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5992690043508606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.46426089881225424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0198307712720032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5252740111897536, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3561057446805032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8572462511017116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.26607550366297905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.025434926347570497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14043456347648509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1786009717954324, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.005289403042689711, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8860563995592017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1428173079703038, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13046088997334762, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139137439137373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.403716325789381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4173507648515421, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7504831188448544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7096507917736552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5799897232284215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.816950718071801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5828769857782192, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.361247002146709, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15155546832117395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2319860458205274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.442001933638877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8017615102847553, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4947481392038322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19561565975019393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21009262570109893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.238386516433567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7022573067767204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14185458513706106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7712661853537909, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7688535789621538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3378431701207814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06213390774495714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4445569080552643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9087965185566718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.323561120676205, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.790374598723273, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6296243268987034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5143386374906238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8686224864492187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8422372029304138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.286837218690109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36808283336135855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8803912939055617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3648157491338943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.401921756624679, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6996535727683695, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3723581092631132, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34493071193323255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8464495169646764, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7600368466197214, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1156373062903941, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0233816089047507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0198307712720032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9144714661424096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1070163031202018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1185643109043197, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22558916496777992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.06130173697663506, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4272707945140185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6933774024147025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6283566009254282, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9691176032033011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3005845492960569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.2083457194554006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.606257083084177, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3729184787965436, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.25574053265836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.921212712574476, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15812531679694028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9673920724259135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4942259821979136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7092981422258522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.341334736016198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8255072737464496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2215349925175252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4616985380202117, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7130066676110927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0749820977084623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4427075624417816, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38477225004539317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5702257806358284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43129900877111627, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9137803677208948, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4893414215701243, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2161261967380628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5816352060424118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8835474024995822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5154238664502505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8974159969502407, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37270890706802784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3697175054950828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.450952155801928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38477225004539317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2836350846408773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7245161027194755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.204756528964336, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.15812531679694028, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.181811889121368, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0253405013454637, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.53383128860979, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9855164410244823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2538818650864, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35785355282708464, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15898409830360472, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7910661802481209, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.553193671754971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.450952155801928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7664844856286417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2836350846408773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6447890031663128, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8478726630705502, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2176930111543192, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9639535418748295, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 6.03848431166214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39503346024562047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003985059834521715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4511877096443029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2199965047159007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7031560772813827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1032332634116089, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17977219472790254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.010702746996372414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3570775227409806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.421282980880894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1916119118790136, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1330368818807284, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7688535789621538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3378431701207814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06213390774495714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5680295615169202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9087965185566718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.28068195467975215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2697366463919545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6933774024147025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.9336837909977014, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.44339756326830065, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.115817460463612, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2730491171210566, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.68517368233074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5172498674092816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9144714661424096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8422372029304138, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5115649242623542, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3386628572804593, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6495288481723571, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7589518552384626, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4339949926949482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36808283336135855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1746379580053956, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.133837787262491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5026037663993637, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0538293705041468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.875922751407347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.652671951019254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.585493195862447, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48033989836368296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3813987379255491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11169494565747473, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3707642144971389, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2185149465809193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16361273687391842, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139137439137373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11600110858873099, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.403716325789381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7096507917736552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6170331927233081, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43150884472465795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4840341842981977, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003985059834521715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5048962426148558, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6810002022853766, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.788476744374508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17977219472790254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7295019952587676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3570775227409806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.421282980880894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13980527647460783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.95552703724826, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6320977053852221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3650889952509938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04516531063378783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5523405583499964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.056984582330674216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1267689019464338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6728408676153502, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4067378588925532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1089172496134703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5609473435796817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.127138566962868, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8668927242293317, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.29982085371385137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47428830676171785, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2325852430232533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4649775530272158, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8856443279215142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.816950718071801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10932598491290677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6027023677253384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6901620165696183, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.442001933638877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31454292291623853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.286837218690109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2040259025529179, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8803912939055617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7022573067767204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14185458513706106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.795100031162686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.816950718071801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06213390774495714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.832567018870275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.796981853439297, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22249131462299518, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19561565975019393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.15074345949095794, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5143386374906238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6336981961256907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7022573067767204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.015525363500066974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4909053255899085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7784296026219666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2817303578974877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18718099834499624, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.784464764201925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5632327905341494, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.226262540118345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35558503454457746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5670010812911386, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003985059834521715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5523405583499964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7506137702323112, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2199965047159007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4431826305790612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24501891965780664, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7295019952587676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.009841155258075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1089172496134703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.202968986723612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7579999538880933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3248025903058844, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.470838248441599, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4496237933497573, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48033989836368296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705044774415371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9974933683971988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8860563995592017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03065428163556455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139137439137373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12904594181685014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.286908850455289, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4002517875807894, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7096507917736552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10611570487337829, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2948233008878098, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3650889952509938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1734521435408638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00999815922552555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5523405583499964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.056984582330674216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6455110457890276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5540389945367798, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4431826305790612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4067378588925532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5173300462670183, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7851779174021525, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6572416034039575, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5609473435796817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3726402753372384, enabled: true}
species:
  - id: 113
    best_fitness: 10
    last_improved: 78
    created: 61
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10009, 10010, 10012, 10013, 10015, 10016, 10019, 10020, 10021, 10022, 10023, 10024, 10027, 10028, 10030, 10036, 10037, 10038, 10039, 10040, 10042, 10043, 10045, 10048, 10050, 10051, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10062, 10063, 10066, 10068, 10069, 10070, 10071, 10074, 10075, 10078, 10079, 10080, 10081, 10082, 10083, 10088, 10089, 10090, 10092, 10093, 10094, 10095, 10096, 10097, 10098]
    representative:
      id: 9908
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.9144714661424096, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8422372029304138, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3723581092631132, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.06130173697663506, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8464495169646764, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.36808283336135855, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.939069883747122, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.133837787262491, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5026037663993637, enabled: true}
  - id: 191
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [10034]
    representative:
      id: 9965
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.15130677120986236, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7198498586544541, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.18998890691190432, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4743369953055375, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.154505163950988, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8565671007170585, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3741295644131173, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.0628450420890152, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3651658086833651, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.3570775227409806, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.9477648860267333, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 192
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10029, 10033, 10035, 10044, 10046, 10073, 10085, 10086]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6312996439115689, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.5424764296247524, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.9933522426713661, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1438337496693734, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8630820867893944, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5428148763104272, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.157723750116312, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.17668136714201008, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.2862011323168359, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.888417990750982, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.688799360526435, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.33244417354918626, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8441083545049698, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.188608669257429, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 193
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10011, 10014, 10053, 10061, 10076, 10099]
    representative:
      id: 9958
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.3378431701207814, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1722866524673188, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.1738413470579402, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.539483307689402, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3741295644131173, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6296243268987034, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.981503435964245, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.3076637330126535, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 194
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10007, 10008, 10025, 10026, 10032, 10041, 10049, 10052, 10064, 10065, 10067, 10084, 10087, 10091]
    representative:
      id: 10007
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.4039144864113986, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.131292598581406, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6489548979347052, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5119533638500586, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3180871193772288, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.19188727410548273, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2697366463919545, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2390809445564823, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.008279590047015, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.13643039736070894, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9691176032033011, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.3005845492960569, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.426065802539526, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.37894317726616406, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.2507406006581326, enabled: true}
  - id: 195
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10017, 10018, 10031, 10047]
    representative:
      id: 10017
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.00229529160382, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.09342364250951785, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.4083783004479116, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.19098939337676676, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.23713549357810326, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.5129474604736122, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.17977219472790254, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7295019952587676, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8051163311016205, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.421282980880894, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6121820414315098, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5868409976777317, enabled: true}
  - id: 196
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10072]
    representative:
      id: 10072
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0270863717252994, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5620171799525566, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0240610769709317, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7021079808197902, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.9919736569573523, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2992589762315305, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9301206252584645, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.5175062494834184, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7426467569862969, enabled: true}
  - id: 197
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10077]
    representative:
      id: 10077
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3442630744683846, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6328307394924081, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.4663821459189175, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.0532779434168151, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.4508896370016537, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6656899516358776, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.5992690043508606, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.46426089881225424, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.0198307712720032, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.5252740111897536, enabled: true}
champion:
  fitness: 10
  generation: 78
  genome:
    id: 7878
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
history:
  - [0, 1.0289365601593212e-67, 1.0289365601593212e-69, 1.023778950938224e-68, 0, 6, 4, 6, 20, 0]
  - [1, 0.1691426562657658, 0.001691426562657658, 0.016829481806328022, 0, 110, 3, 6, 20, 0]
  - [2, 0.1691426562657658, 0.0016914265626578188, 0.01682948180632799, 0, 200, 7, 6, 20.01, 0.01]
  - [3, 0.1691426562657658, 0.001691426562657658, 0.01682948180632802, 0, 300, 8, 6, 20, 0]
  - [4, 0.1691426562657658, 0.0016914265691863964, 0.01682948180567188, 0, 400, 4, 6, 20, 0]
  - [5, 0.1691426562657658, 0.001691426562657658, 0.01682948180632802, 0, 500, 6, 6, 20, 0]
  - [6, 0.32062153750291583, 0.0048976419376868165, 0.03591778373235099, 0, 679, 2, 6, 20, 0]
  - [7, 0.32062153750291583, 0.003206215393198361, 0.03190144018629504, 0, 700, 6, 6, 20, 0]
  - [8, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 800, 5, 6, 20.01, 0.01]
  - [9, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 900, 6, 6, 20.02, 0.02]
  - [10, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 1000, 9, 6, 20.03, 0.03]
  - [11, 0.32062153750291583, 0.003206486868991193, 0.03190141301631049, 0, 1100, 5, 6, 20, 0]
  - [12, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 1200, 7, 6, 20, 0]
  - [13, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 1300, 3, 6, 20, 0]
  - [14, 0.32062153750291583, 0.0032065568531632147, 0.031901406049193295, 0, 1400, 8, 6, 20, 0]
  - [15, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 1500, 9, 6, 20.01, 0.01]
  - [16, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 1600, 7, 6, 20, 0]
  - [17, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 1700, 5, 6, 20, 0]
  - [18, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 1800, 6, 6, 20, 0]
  - [19, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 1900, 5, 6, 20, 0]
  - [20, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 2000, 7, 6, 20, 0]
  - [21, 0.32062153750291583, 0.0032062153750291584, 0.03190144018812097, 0, 2100, 7, 6, 20.01, 0.01]
  - [22, 0.6418875631663571, 0.00962509100669273, 0.07110229084703708, 0, 2207, 7, 6, 20.13, 0.1]
  - [23, 0.6418875631663571, 0.006418876715899502, 0.06386700602958198, 0, 2300, 4, 6, 20.17, 0.2]
  - [24, 0.6418875631663571, 0.006418875631663572, 0.06386700613855052, 0, 2400, 8, 6, 20.05, 0.2]
  - [25, 0.6418875631663571, 0.0064188756316635705, 0.06386700613855052, 0, 2500, 6, 6, 19.76, 0.15]
  - [26, 0.6418875631663571, 0.0064188756316635705, 0.06386700613855052, 0, 2600, 2, 6, 19.56, 0.13]
  - [27, 0.6418875631663571, 0.0064188756316635705, 0.06386700613855052, 0, 2700, 6, 6, 19.48, 0.04]
  - [28, 1.824963700974477, 0.024668512641408343, 0.19187648636631252, 0, 2833, 3, 6, 19.74, 0.14]
  - [29, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 2900, 6, 6, 19.92, 0.18]
  - [30, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 3000, 6, 6, 19.62, 0.07]
  - [31, 1.824963700974477, 0.03649927401948954, 0.2554949181364266, 0, 3100, 4, 6, 19.7, 0.02]
  - [32, 1.824963700974477, 0.0465203835728566, 0.27292483899133874, 0, 3200, 4, 6, 19.71, 0]
  - [33, 1.824963700974477, 0.01824963700974969, 0.18158159556452025, 0, 3300, 6, 6, 19.63, 0.01]
  - [34, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 3400, 8, 6, 19.81, 0]
  - [35, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 3500, 6, 6, 19.95, 0]
  - [36, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 3600, 2, 6, 20, 0]
  - [37, 1.824963700974477, 0.018274035142883845, 0.18157930571855155, 0, 3700, 2, 6, 20, 0]
  - [38, 1.824963700974477, 0.018249637706530642, 0.18158159549449152, 0, 3800, 1, 6, 20, 0]
  - [39, 1.824963700974477, 0.018249637009744815, 0.18158159556452122, 0, 3900, 4, 6, 20, 0]
  - [40, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 4000, 4, 6, 20, 0]
  - [41, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 4100, 4, 6, 20, 0]
  - [42, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 4200, 2, 6, 20, 0]
  - [43, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 4300, 6, 6, 20, 0]
  - [44, 1.824963700974477, 0.018249722957325337, 0.18158158692847748, 0, 4400, 4, 6, 20, 0]
  - [45, 1.824963700974477, 0.0182496374670566, 0.18158159551855968, 0, 4500, 5, 6, 20, 0]
  - [46, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 4600, 5, 6, 20, 0]
  - [47, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 4700, 5, 6, 20, 0]
  - [48, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 4800, 6, 6, 20.01, 0.01]
  - [49, 1.824963700974477, 0.01824963700976034, 0.18158159556451933, 0, 4900, 7, 6, 20, 0]
  - [50, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 5000, 10, 6, 20, 0]
  - [51, 1.824963700974477, 0.018249637009744774, 0.18158159556452125, 0, 5100, 9, 6, 20, 0]
  - [52, 1.824963700974477, 0.018249649794103727, 0.1815815942796884, 0, 5200, 11, 6, 20, 0]
  - [53, 1.824963700974477, 0.03649949347548612, 0.2554948867948989, 0, 5300, 7, 6, 20, 0]
  - [54, 1.824963700974477, 0.03290084383307499, 0.23170724138834237, 0, 5400, 7, 6, 20, 0]
  - [55, 1.824963700974477, 0.033006526688164735, 0.23169348577825521, 0, 5500, 4, 6, 20, 0]
  - [56, 1.824963700974477, 0.019878776863017537, 0.18214047827470073, 0, 5600, 2, 6, 20, 0]
  - [57, 1.824963700974477, 0.023544188451443057, 0.1885572161572144, 0, 5700, 3, 6, 20, 0]
  - [58, 1.824963700974477, 0.023546214809453257, 0.1885569642135656, 0, 5800, 3, 6, 20, 0]
  - [59, 1.824963700974477, 0.018249651473226557, 0.18158159411094313, 0, 5900, 3, 6, 20, 0]
  - [60, 1.824963700974477, 0.01824972770658996, 0.1815815864513865, 0, 6000, 3, 6, 20, 0]
  - [61, 1.824963700974477, 0.01824963700974477, 0.18158159556452125, 0, 6100, 3, 6, 20, 0]
  - [62, 1.824963700974477, 0.0182496370479745, 0.18158159556067893, 0, 6200, 4, 6, 20, 0]
  - [63, 1.824963700974477, 0.01824963701037334, 0.18158159556445727, 0, 6300, 5, 6, 20, 0]
  - [64, 1.824963700974477, 0.018249645720431588, 0.18158159468908447, 0, 6400, 3, 6, 20, 0]
  - [65, 1.824963700974477, 0.0182496370097486, 0.18158159556452047, 0, 6500, 7, 6, 20, 0]
  - [66, 2.20672901386099, 0.04031692714848321, 0.283506613485837, 0, 6678, 4, 6, 20, 0]
  - [67, 2.20672901386099, 0.023354543604825827, 0.21981082058783308, 0, 6700, 5, 6, 20, 0]
  - [68, 2.20672901386099, 0.025027990633651513, 0.22123861873102027, 0, 6800, 4, 6, 20, 0]
  - [69, 2.20672901386099, 0.02217429472567932, 0.2195585914004339, 0, 6900, 7, 6, 20, 0]
  - [70, 2.20672901386099, 0.022073542746310116, 0.21956614498989624, 0, 7000, 2, 6, 20, 0]
  - [71, 2.20672901386099, 0.022129748677536306, 0.2195613666757812, 0, 7100, 2, 6, 20.01, 0.01]
  - [72, 2.20672901386099, 0.022067290138611487, 0.21956676458903712, 0, 7200, 1, 6, 20, 0]
  - [73, 2.20672901386099, 0.022564213429079126, 0.2195724913420335, 0, 7300, 2, 6, 20, 0]
  - [74, 2.20672901386099, 0.02206729969306238, 0.21956676362879834, 0, 7400, 2, 6, 20, 0]
  - [75, 2.20672901386099, 0.022067290138609898, 0.21956676458903743, 0, 7500, 1, 6, 20, 0]
  - [76, 2.3699904205765323, 0.04576745041630246, 0.32057825227446857, 0, 7663, 4, 6, 20, 0]
  - [77, 2.3699904205765323, 0.02369990496795171, 0.23581106937706597, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 0.12369990420576532, 1.020228836896767, 0, 7878, 9, 6, 20, 0]
  - [79, 10, 0.1682122450612966, 1.0617709189905251, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 0.14927053952722003, 1.0484620117360832, 0, 8000, 7, 6, 20, 0]
  - [81, 10, 0.1255706351286335, 1.0245085425127318, 0, 8100, 5, 6, 20, 0]
  - [82, 10, 0.1255706351483026, 1.0245085425103235, 0, 8200, 5, 6, 20, 0]
  - [83, 10, 0.12176747144089779, 1.016147107228715, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 0.1217674666946789, 1.0161471077974662, 0, 8400, 3, 6, 20, 0]
  - [85, 10, 0.12176746669467871, 1.0161471077974662, 0, 8500, 5, 6, 20, 0]
  - [86, 10, 0.12176833204093587, 1.0161470041373202, 0, 8600, 7, 6, 20, 0]
  - [87, 10, 0.12176746669467871, 1.0161471077974662, 0, 8700, 6, 6, 20, 0]
  - [88, 10, 0.12176746669467871, 1.0161471077974662, 0, 8800, 5, 6, 20, 0]
  - [89, 10, 0.1, 0.9949874371066225, 0, 8900, 8, 6, 20, 0]
  - [90, 10, 0.20000000000000015, 1.3999999999999975, 0, 9000, 4, 6, 20, 0]
  - [91, 10, 0.10000000001479797, 0.9949874371051334, 0, 9100, 4, 6, 20, 0]
  - [92, 10, 0.10000000001966908, 0.9949874371046399, 0, 9200, 8, 6, 20, 0]
  - [93, 10, 0.10561347628341221, 0.9959904142238394, 0, 9300, 6, 6, 20, 0]
  - [94, 10, 0.1, 0.9949874371066225, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 0.1, 0.9949874371066225, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 0.10000000000004422, 0.9949874371066136, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 0.1, 0.9949874371066225, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 0.1000116033379602, 0.9949862776247297, 0, 9800, 6, 6, 20, 0]
  - [99, 10, 0.10000042971823374, 0.9949873939274972, 0, 9900, 4, 6, 20, 0]
# checksum fnv1a64 287565ef5de007a3
