taugait_checkpoint: 1
generation: 99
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

rng: 13906730807082915800 16057608006707374742 9085797920387162073 10120027428928859080 13531629087082880563 18307099303439226073 127764490942225157 17764612919731327529 12466579979215567502 1960004033464284196 14112937771892314780 7688278938843628966 16422157680694636850 15289708862833103515 6145383465298829640 14129043073538157567 9182486479085889960 7504803171090842746 17597853981218182350 743853257352485979 4393574040101997284 10779676505061500362 2827753198316662257 1448276373265943514 3048764167265432523 16372681822636084475 10727628537988705118 2003105024900252929 10504155215625189676 14416159265692728167 11157585615459703531 7433739162615410210 6289222929170484215 1517246146456325894 4853319058938432880 16855407507585449421 17867459177899039267 7147555205174997532 5543791116072133167 9318897071226876248 1225628921887642598 1272612676772861618 17506754984530656321 12287453290171667167 3008937889668816401 3907382853210879115 14023396782134549605 12236792229445666573 4028128144098351531 8761269903363723011 4384288281686081168 3164764646157954790 5019613270866480851 8649915454021598884 1362181087937921016 11163031825387648872 12100175341609140240 351087775134315785 753599146298826071 14244901287079085683 8862268166957001949 2196424769102928040 5922316485281756051 6192306547782068795 2020758004160656024 14703595597733032478 2833430083775149407 14906526782602203891 12883022876700979968 3560895084437313333 16088106966660154635 9893025933465209734 2040620961118342099 8002651380144092473 4188593218737136319 362455137097143359 1976717427480666226 13545477811970810726 15665728026615851557 10713803290137967668 170557936878410782 14860489121466112885 17565607082363260505 10574289501435977171 10274452447468377132 16444753742170686486 11196346072887470711 1180886234339163780 15518910973750310061 2290742376176140844 9206523182551890135 3451693340612475616 16931264461945958581 12746050141252545857 5764333551478624061 12868005349674325627 6591049903476307018 6382847980918867434 3050024806229960364 16806846587690196148 3978254854969560745 17584549836230380369 12096815133099222099 9503041930449506324 14698835697584275208 8700385475047120197 11578054221143095897 15238026775294335796 7956541179538463759 13122292940542831396 4643315508083178330 10526987518867414861 1525352522178435918 11959648006866570080 17860603997716423130 11605835211034681105 3331261376346308784 17660228478072804448 7197762317811581437 7951142508915746312 7238949120012281225 12362109278896367269 8981846704782669918 10396174405218382506 4730211370909445532 1271733537327787024 9210190979232004744 48415995689694504 8138010069930688067 1437770021670304492 17445374744513448336 11953097050226730682 10930228930134685873 17481420852008729576 11196980921118565443 10558087749777572195 145963718843790043 11579143444988059890 17836553719224779476 14525319205150954567 5850185702520363224 10770130804774262304 17772136861606944836 9400956058021226458 16974861241978161678 10385173849501854401 13072145655651893873 3707972353344519231 5750266990119230584 7299151101631054028 13292927209977115113 3270346366667761811 16602953224342647770 4701783163629264681 11636354809755281057 15777202574202671391 6771812481148254232 3734085218990465542 6201036753591449538 13575015942159149090 11335246729398423224 553444706191395444 818217387637549639 10933675179767229421 13870730629341839236 5180999535623544221 10894239675929560496 17608080937603617593 8039209990196696871 14751163843266124291 4327101674715417034 3701759465749389335 3029751239660813225 14578470014444307475 13726579844428008293 8472038986618120775 16730623677114857039 3905577726647625946 3272564617762247821 4267021095585880698 3032340964929418479 6827019550485034090 16761079806739356035 12979250237418885823 8181975086597278981 4774663198102780449 16589732058069778034 15619540749052445343 16363710089006227622 14072659250260072845 13336761312482690357 5434730382573411648 8587422644731827481 11618594257397401844 483592887177124783 13232619613351028582 154583992326551429 7110997789549152738 1148658944242807176 9367771917570768950 5390385351221590076 11473999998090999420 1260085431413321529 11120226149564684231 6146910327450407384 10970655690212143786 4272514716887071329 17011104214714130125 973811366566458507 13170571743571029877 2802948365472080014 9212625905354200318 11979942645133881747 13421346086383427415 11221881772201162342 5179529449121167194 11794998005744030539 1398124649652722471 13982378117783354527 13846996145365918460 8306562519997636190 16055859917904019390 13466864628962985217 17561273658457131805 6687152491706014637 5447846020969912316 14777450037077486359 13012767106399493 11321610583787652903 6227447282554127588 11145289393815300730 7418532632667337269 9588323450856663080 1390954506182731241 7938346303160066835 12775492050008909695 13213997520637524529 14388205228059517798 6309242131469561783 1074093356016083299 16877478228511965925 2104181504324872907 3338105244056137423 2903993781306305664 3408199616156687291 17258497728575519807 9627421145502655022 14549276560424621565 13817125185512410989 12273320080739018333 527791461178281616 1396771784490133409 6220405258159639463 17731146107487197004 12473500999961534429 2493312161981247078 17940172358876257248 6291205345730354931 3691757095499031139 16240244803903540160 17036458848753019510 4732392716316393026 13132050527902849909 16501423204721321577 3825001717180884833 3788855357797099588 4127433523900173539 8677781833953182388 18166153195747381016 14361846882714510286 13241516760665609961 13234140105245653824 8247669171812506489 12953073941865371332 1673963106796192390 8877946273698328569 10095631249565301929 17223420736549805950 6882552091507698700 10206215236968647148 8274270515237707567 3666644934344690466 7304477935953686549 535308983456909704 16004891102832873906 12978457500889790288 1271119354612863615 14243366158065772013 12036957112257871363 5742164423341947543 11420760015244937341 3549172397654632413 10451338855273522344 14790133062442049844 4279252778980626424 14507068812009374290 13893658332800578438 10156653866853156586 3991266009263047922 16685553452916741112 15424566678360237819 2922781664159543860 13467262900862778884 1735871650217970384 12521191669219839008 6336202066717783257 7510918920352981898 15869291447000505103 13772055642465146919 7578811986414462537 9281742032907334138 17352139241507707635 54
next_genome_id: 10000
next_species_id: 28
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [1, 5, 1], [1, 6, 6], [2, 5, 2], [2, 6, 7], [3, 5, 3], [3, 6, 8], [3, 8, 12], [4, 5, 4], [4, 6, 9], [4, 9, 14], [4, 10, 16], [7, 5, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17]]
  splits: [[0, 5, 7], [3, 6, 8], [4, 5, 10], [4, 6, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04356573804976421, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8928822616097893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16825275928859074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8736498072238592, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2788255579167123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.690237085860551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8554233023461038, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9309353225050794, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.677281026657381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5595705668391657, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.390245448462363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.121080181907397, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5407461197902284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8457770167232956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0860059322125344, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3588035432008955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0858349238721345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05038242993655517, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21524331005070296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7483912790781035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8174542026014107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.74256695721789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5402609367829512, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8492453418406087, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7917360047608577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.022550015794516515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6081680261290336, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4194790751139509, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5897640660245758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9965850173377018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9750090866168963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8997416349978284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.686481320654046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27222810772615436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9756212598402401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5407461197902284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5465056786683773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4831452414082962, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2522381410742397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.184514239652557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43812633060315354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5378830630631226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4267651344223609, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9688003073313682, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.053702999934389, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7495239453897633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.193647000727546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19065332040701366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.49969842094059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.437148564663728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.665020757873693, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6421571938281884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.776595765922041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8924108759818519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3372943547736568, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.534062697464503, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7187799103860719, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9750090866168963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9077663613457513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7435873602479677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4510912254921653, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7573658206533702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.265669075466987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.0751151675248254, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2771632693214143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36257313447274675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1046615092410702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6999961850625724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5465056786683773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8701529646264012, enabled: true}
  - id: 9912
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
      - {innovation: 0, source: 0, target: 5, weight: -0.13777318936060923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28298596824963707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.728433796781566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632141704510014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2215097976783644, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9077663613457513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3085813604369141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.534737287245173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.265669075466987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4929571410927064, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5892296943844744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3709379025579326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28298596824963707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.728433796781566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8758907348373945, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032211831762472956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.244822350406448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02301109333161, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5181155984828294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.17473599032198422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.193647000727546, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19065332040701366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.49969842094059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5513792084559648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.665020757873693, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3346719424194327, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36977730605111087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5195431674782803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6735168345755982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4659583942731134, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8823420699153686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27419647034478833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1082138674558661, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07010219307583626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4182995534948115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8739836215447219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1046615092410702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13443756592976075, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.650010634940887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3248344515469674, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41854201731567153, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7917360047608577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.285514873060941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5366342520649887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5897640660245758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28552239837480187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5216382601484786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8127054046026475, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5470950396384147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1182688716247005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134192554682477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.390245448462363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.27242636582694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3144329757637808, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9770962028015823, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.244822350406448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6421571938281884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.776595765922041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4724951424826802, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.33317538163480104, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5861833984035887, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6999961850625724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10590457129378184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35395073756805284, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3304126967029148, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21524331005070296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.655938773776016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4779992643969113, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6228560703813824, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17271390327489722, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0355093116461878, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5271505365316513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632141704510014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.053702999934389, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13777318936060923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5892296943844744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5696016283186953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6530956739320117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1977795518402552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.053702999934389, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8997416349978284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8119537871000286, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8137389552577305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07513043174574674, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7202019295459827, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032211831762472956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.269637702837377, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2215097976783644, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.27242636582694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5687322727513743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.655938773776016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49691132616034794, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4693329037734822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3709379025579326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26010765902745736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7074073555517542, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4610729856710094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.265669075466987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9750090866168963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3680761629610707, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27026982612079076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12116625874498965, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9756212598402401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.655938773776016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8004015752774327, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9077663613457513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5892296943844744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.022550015794516515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28298596824963707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5038886721389435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632141704510014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9750090866168963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.053702999934389, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2577487338125809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7072987921572906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9346788513542783, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2215097976783644, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3588035432008955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5696016283186953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.03152680221118215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8465662815761001, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134192554682477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1641855665678635, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6653230456186743, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5470950396384147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.234752436531655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0218623609197417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.14250928472979474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6301003285405, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5470950396384147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.35124448440398, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1182688716247005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1997541372522924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21524331005070296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1020238109155196, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18949340568514073, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3051392909314523, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5420905627810182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8400891056262023, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5271229915482651, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.123020409140306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.44411799354551007, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27026982612079076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7203603588302303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7170424257377563, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.2798977647946845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0165586223163834, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9077663613457513, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9100329204571045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.022550015794516515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.015294619960299, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8970669465150103, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.090414596913002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2315072937542997, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9750090866168963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.197608909949412, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7917360047608577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5374970401281292, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36977730605111087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.347440109880994, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6735168345755982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5216382601484786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8127054046026475, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13777318936060923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8928822616097893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7624893825729148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1196255741225563, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4552686238420607, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632141704510014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8683476670621788, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.059921465830789, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.690237085860551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134192554682477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9756212598402401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5407461197902284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5465056786683773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8126829513827721, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1182688716247005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.9565051216285445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5077454080619375, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5004253226532278, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7513277613973695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2795875301283082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1374503229379474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.053702999934389, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8997416349978284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27222810772615436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6370146642280887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4831452414082962, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4830022885274856, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.965240555323445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0107795391939527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5926367244940653, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28298596824963707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.728433796781566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8388405387991553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7062238552231683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49691132616034794, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.294623146766634, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8278850477659336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.022550015794516515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.265669075466987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37746181446667193, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0690836913792365, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2941929848612555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9128318667920032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8487522105538119, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28298596824963707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25907282049255564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5038886721389435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632141704510014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2215097976783644, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9156801880640209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1649655136912977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5034676714004869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.1608138453178096, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2985327693319657, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27026982612079076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.8742669991602807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.655938773776016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9417643347507336, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06459420498270263, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.235150473665201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30932685104756275, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.390245448462363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7838330899358437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6730245546206968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0860059322125344, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4205606786722984, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0421983430906745, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4850655368150665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.690237085860551, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2134192554682477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9756212598402401, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5407461197902284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5465056786683773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8554233023461038, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13777318936060923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5892296943844744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18704288923897128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5038886721389435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632141704510014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.053702999934389, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.34634369675998744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20868257386421035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.265669075466987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9750090866168963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8701529646264012, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7917360047608577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36977730605111087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2653907125420694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.655938773776016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5216382601484786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49691132616034794, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3089147306709219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5232439853134623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39280137045526625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28298596824963707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4309761293886745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5038886721389435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632141704510014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9512288108037958, enabled: true}
  - id: 9958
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
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.501175433089849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 9959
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8556551435575888, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04037202960499753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5271962058999564, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3054553018470942, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3393713857935383, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4132218485353059, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5612921062132684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.487062874234523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26010765902745736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.390245448462363, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5407461197902284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.244822350406448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5892296943844744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3588035432008955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.28298596824963707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.728433796781566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5038886721389435, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5632141704510014, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.793328005233508, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.965240555323445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07502884623443218, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.5897640660245758, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8127054046026475, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6421571938281884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.552828537429198, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0785674957072238, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9503817691883283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8202234691358552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9602168983562569, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2215097976783644, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.27026982612079076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.965240555323445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6373087950375254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.046544214247250804, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.728433796781566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.655938773776016, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8273421473115259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.053702999934389, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4869059866991647, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0098542499808536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8886959171231628, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.06517693341336972, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16825275928859074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.033490996284578, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8794424238822571, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.816965305776447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3709379025579326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.487062874234523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3292369576953903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.577002337616795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.03686985394460541, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3283765567209986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3709379025579326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.6999961850625724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13777318936060923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.020715586207002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18071818168820497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.728433796781566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.8388405387991553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8053371253066732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49691132616034794, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6421571938281884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.776595765922041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.670787301737066, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27222810772615436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9602168983562569, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.973638617049913, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7022206819061859, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.27242636582694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12060275028696837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7447253037887318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7298333942658086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2215097976783644, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5761542532269595, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.982994096838972, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43812633060315354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43712218013026166, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11005859424788572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7178717321809374, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9602168983562569, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0470197681866744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.053702999934389, enabled: true}
  - id: 9972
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
      - {innovation: 0, source: 0, target: 5, weight: -1.5862671809043927, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8997416349978284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5924346727948013, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.793560029562477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.6569429983708144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4831452414082962, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5965545549761062, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0107795391939527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6257298409032157, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26146343485970924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8985134498204734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.860636607774859, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8246571550098099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.686410704097706, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49691132616034794, enabled: true}
  - id: 9974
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
      - {innovation: 0, source: 0, target: 5, weight: 0.27026982612079076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.965240555323445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.34621711869972377, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.8269577231262932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21524331005070296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.658051037037198, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.728433796781566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.05602084467409, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.34918686376815855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.1263126227906888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8701529646264012, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.972536731902181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.570938691730424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.022550015794516515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.971465552916428, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10404693960997502, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.524966635060152, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558393679725025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9750090866168963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3608007479482405, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.885583121914384, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07988769367737092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0823128220141824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.4237340797747917, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5509987246823691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.123020409140306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7022206819061859, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4376682360628228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5299328314655387, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.042007822557946176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1040395189085854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.00030076802406323044, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9675204582751368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.3944563198284325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8518798148545328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.8852595299922164, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8554233023461038, enabled: true}
  - id: 9979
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
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8997416349978284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9424144435113286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.005195418018198117, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6230716882051066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0842383639280326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.703835821634702, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8043893736695593, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.27242636582694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3684804101224408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5691958811180708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19742594154754461, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.299408451031378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2722915104191141, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7435873602479677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.022550015794516515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0555869788653856, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7369148010223701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.265669075466987, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5216382601484786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8127054046026475, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3588035432008955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5626052552245202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5696016283186953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.21524331005070296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.355975974706392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5926896151844124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9563031255870242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6013380385006457, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5181155984828294, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.05674749689242775, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1149914881473455, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.19065332040701366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.49969842094059, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5513792084559648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.610719673736593, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.665020757873693, enabled: true}
  - id: 9984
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
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.415363975849442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.058931085615042234, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0639458015060086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07988769367737092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1093757571810126, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.863298962459762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7941823381732394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.914641621923941, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4396999750000528, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27222810772615436, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.7184582911643873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.076518946728539, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4831452414082962, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5239951076553857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.487062874234523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26010765902745736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.7313110610354068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2304502558661756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5105643671086497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2215097976783644, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.36722765351953, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.997420059165612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4452441604967236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1046615092410702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.7144344773147853, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8701529646264012, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.653876175697122, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.072079996370449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.359541685640438, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4633620649600072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.665020757873693, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06867189074237684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.100744005612072, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3709379025579326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2868730547825022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26010765902745736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.686397829140839, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.032211831762472956, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.244822350406448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6785297497894466, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.2284002898359563, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.285514873060941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36977730605111087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7028322667499168, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.519970617412244, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.521577788295243, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5216382601484786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5411056857512893, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.13777318936060923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.776595765922041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4876642254311123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07988769367737092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.728433796781566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.564797124340392, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2832470291319598, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7022206819061859, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.415363975849442, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5620629716410961, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7781704565222989, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8536104108704694, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.501175433089849, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.930447671224239, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41755640176887376, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8997416349978284, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.46343005657056, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36834376022225185, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.0842383639280326, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6735168345755982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8127054046026475, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5470950396384147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6351039603023176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1182688716247005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19527727070215267, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9505405853546711, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.2028902724191655, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.27242636582694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5741040517696672, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2073355591593629, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5234761808891333, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20843837775416008, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.123020409140306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7647315596997151, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2874198284341283, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7616309558513343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7953772519506972, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9453928850208846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1046615092410702, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.303420038687046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.670361715611095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3383242439596805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8701529646264012, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.159762628271669, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7917360047608577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.234481965083847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.285514873060941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36426958507175716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42195046632279365, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2514101444795642, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.123020409140306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1954285449465716, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3499215982227704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.7203603588302303, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1182688716247005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.286327640841952, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16513924123260337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4545465083587779, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.1081969817730672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.78331578066114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4466714417862208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0165586223163834, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6421571938281884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.776595765922041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4876642254311123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.858528098026782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07988769367737092, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5402601753110967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6169535972884006, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9602168983562569, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.7941823381732394, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6427858089524624, enabled: true}
species:
  - id: 0
    best_fitness: 4.489904405745352
    last_improved: 62
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9817
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7954009440484386, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.840536038849415, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.07300090603239462, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.7021745931160046, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.1943876389577, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.1619164158940773, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.1843996149587395, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0930509295190411, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.306357786358311, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6090960099189155, enabled: true}
champion:
  fitness: 4.489904405745352
  generation: 62
  genome:
    id: 6294
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04356573804976421, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8928822616097893, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5054775759865415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1368378452713905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028067713577592912, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5800994666941666, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16825275928859074, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8342202394571123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.4947406857818595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5190770479400547, enabled: true}
history:
  - [0, 2.253407752327918e-228, 2.253407752327918e-230, 0, 0, 39, 1, 6, 10, 0]
  - [1, 1.529560954597818e-62, 1.529560954597818e-64, 1.5218939341136378e-63, 0, 172, 1, 6, 10, 0]
  - [2, 1.529560954597818e-62, 3.059121909195636e-64, 2.1413853364369428e-63, 0, 200, 1, 6, 10, 0]
  - [3, 1.529560954597818e-62, 3.059121909195636e-64, 2.1413853364369428e-63, 0, 300, 1, 6, 10, 0]
  - [4, 1.529560954597818e-62, 1.529560954597818e-64, 1.521893934113637e-63, 0, 400, 1, 6, 10, 0]
  - [5, 2.51485484787539e-43, 2.5148548478773554e-45, 2.5022489797826726e-44, 0, 582, 1, 6, 10, 0]
  - [6, 2.51485484787539e-43, 5.02970969575078e-45, 3.520796787025554e-44, 0, 600, 1, 6, 10, 0]
  - [7, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 700, 1, 6, 10, 0]
  - [8, 2.51485484787539e-43, 2.514854847914757e-45, 2.502248979782291e-44, 0, 800, 2, 6, 10, 0]
  - [9, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 900, 1, 6, 10, 0]
  - [10, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1000, 1, 6, 10, 0]
  - [11, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1100, 1, 6, 10, 0]
  - [12, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1200, 1, 6, 10, 0]
  - [13, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1300, 1, 6, 10.01, 0.01]
  - [14, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1400, 2, 6, 10.01, 0.04]
  - [15, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1500, 1, 6, 10, 0]
  - [16, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1600, 2, 6, 10, 0]
  - [17, 2.51485484787539e-43, 2.51485484787539e-45, 2.502248979782696e-44, 0, 1700, 1, 6, 10, 0]
  - [18, 1.706643433878471e-32, 1.7066434339036196e-34, 1.6980887763293285e-33, 0, 1896, 1, 6, 10, 0]
  - [19, 1.706643433878471e-32, 1.706643433878471e-34, 1.6980887763295844e-33, 0, 1900, 1, 6, 10, 0]
  - [20, 1.706643433878471e-32, 1.706643433878471e-34, 1.6980887763295844e-33, 0, 2000, 1, 6, 10, 0]
  - [21, 1.0026802462010422, 0.010026802462010423, 0.09976542484050083, 0, 2141, 1, 6, 10, 0]
  - [22, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2200, 1, 6, 10.01, 0.01]
  - [23, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2300, 2, 6, 10, 0]
  - [24, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2400, 2, 6, 10, 0]
  - [25, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2500, 1, 6, 10, 0]
  - [26, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2600, 1, 6, 10, 0]
  - [27, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2700, 1, 6, 10, 0]
  - [28, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2800, 2, 6, 10, 0]
  - [29, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 2900, 1, 6, 10, 0]
  - [30, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3000, 2, 6, 10, 0]
  - [31, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3100, 2, 6, 10, 0]
  - [32, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3200, 1, 6, 10, 0]
  - [33, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3300, 1, 6, 10, 0]
  - [34, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3400, 2, 6, 10, 0]
  - [35, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3500, 1, 6, 10.01, 0.01]
  - [36, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3600, 2, 6, 10, 0]
  - [37, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3700, 1, 6, 10, 0]
  - [38, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3800, 1, 6, 10, 0]
  - [39, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 3900, 2, 6, 10, 0]
  - [40, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4000, 2, 6, 10, 0]
  - [41, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4100, 1, 6, 10, 0]
  - [42, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4200, 2, 6, 10, 0]
  - [43, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4300, 1, 6, 10, 0]
  - [44, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4400, 3, 6, 10, 0]
  - [45, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4500, 2, 6, 10, 0]
  - [46, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4600, 1, 6, 10.01, 0.01]
  - [47, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4700, 1, 6, 10, 0]
  - [48, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4800, 1, 6, 10, 0]
  - [49, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 4900, 1, 6, 10, 0]
  - [50, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5000, 2, 6, 10, 0]
  - [51, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5100, 2, 6, 10, 0]
  - [52, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5200, 1, 6, 10, 0]
  - [53, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5300, 1, 6, 10, 0]
  - [54, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5400, 1, 6, 10, 0]
  - [55, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5500, 1, 6, 10, 0]
  - [56, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5600, 2, 6, 10, 0]
  - [57, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5700, 2, 6, 10, 0]
  - [58, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 5800, 1, 6, 10, 0]
  - [59, 1.0026802462010422, 0.010026802580150842, 0.09976542482862752, 0, 5900, 1, 6, 10, 0]
  - [60, 1.0026802462010422, 0.010026802462010423, 0.09976542484050072, 0, 6000, 1, 6, 10, 0]
  - [61, 1.0026802462010422, 0.01720574022845913, 0.12211205513732337, 0, 6100, 1, 6, 10, 0]
  - [62, 4.489904405745352, 0.054925846519465533, 0.4567595033194746, 0, 6294, 1, 6, 10, 0]
  - [63, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6300, 1, 6, 10, 0]
  - [64, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6400, 1, 6, 10, 0]
  - [65, 4.489904405745352, 0.05049042702000564, 0.44963261542068433, 0, 6500, 1, 6, 10, 0]
  - [66, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6600, 1, 6, 10, 0]
  - [67, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6700, 1, 6, 10, 0]
  - [68, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6800, 1, 6, 10, 0]
  - [69, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 6900, 1, 6, 10, 0]
  - [70, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7000, 1, 6, 10, 0]
  - [71, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7100, 1, 6, 10, 0]
  - [72, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7200, 3, 6, 10, 0]
  - [73, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7300, 1, 6, 10, 0]
  - [74, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7400, 1, 6, 10, 0]
  - [75, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7500, 1, 6, 10, 0]
  - [76, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7600, 2, 6, 10, 0]
  - [77, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7700, 3, 6, 10, 0]
  - [78, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7800, 2, 6, 10, 0]
  - [79, 4.489904405745352, 0.04489904405745352, 0.44673984775262926, 0, 7900, 1, 6, 10, 0]
  - [80, 4.489904405745352, 0.04489904481964209, 0.4467398476760264, 0, 8000, 1, 6, 10, 0]
  - [81, 4.489904405745352, 0.044899122484855176, 0.44673983987106014, 0, 8100, 1, 6, 10, 0]
  - [82, 4.489904405745352, 0.04489904405745391, 0.4467398477526292, 0, 8200, 1, 6, 10, 0]
  - [83, 4.489904405745352, 0.04489904405745391, 0.4467398477526292, 0, 8300, 2, 6, 10, 0]
  - [84, 4.489904405745352, 0.04489904405745684, 0.4467398477526286, 0, 8400, 3, 6, 10, 0]
  - [85, 4.489904405745352, 0.04489904405745844, 0.44673984775262837, 0, 8500, 1, 6, 10, 0]
  - [86, 4.489904405745352, 0.044899044135417183, 0.4467398477447952, 0, 8600, 2, 6, 10, 0]
  - [87, 4.489904405745352, 0.053267565568247764, 0.4536037012387309, 0, 8700, 1, 6, 10, 0]
  - [88, 4.489904405745352, 0.04494639903056233, 0.4467353368498702, 0, 8800, 2, 6, 10, 0]
  - [89, 4.489904405745352, 0.045197241163155405, 0.44671972868729676, 0, 8900, 1, 6, 10, 0]
  - [90, 4.489904405745352, 0.060188285610831345, 0.47047409783142746, 0, 9000, 1, 6, 10, 0]
  - [91, 4.489904405745352, 0.05289092683630204, 0.45294686482778473, 0, 9100, 2, 6, 10, 0]
  - [92, 4.489904405745352, 0.046221977690557824, 0.4468007443437615, 0, 9200, 1, 6, 10, 0]
  - [93, 4.489904405745352, 0.044899060687298806, 0.44673984608129885, 0, 9300, 1, 6, 10, 0]
  - [94, 4.489904405745352, 0.04490247628365208, 0.44673950388587413, 0, 9400, 1, 6, 10, 0]
  - [95, 4.489904405745352, 0.05325740446805959, 0.45266990867538465, 0, 9500, 2, 6, 10, 0]
  - [96, 4.489904405745352, 0.044966801569907774, 0.4467334721823154, 0, 9600, 1, 6, 10, 0]
  - [97, 4.489904405745352, 0.06709034065285222, 0.49631551367792054, 0, 9700, 1, 6, 10, 0]
  - [98, 4.489904405745352, 0.04489917658420462, 0.4467398344351357, 0, 9800, 1, 6, 10, 0]
# checksum fnv1a64 9320f9ba5d2b368f
