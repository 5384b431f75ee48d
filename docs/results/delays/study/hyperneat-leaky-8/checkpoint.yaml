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

rng: 14183395790528921804 7035030798011034875 11881277137942322331 4437877539034801014 12839295992697271611 13016533934065797917 12600551276031001875 17771101366749167627 9408921720702743792 9772554209174061282 3798553582921826070 3596812740182782833 9718483217606052641 12332306522574349684 3330885803557598860 1378228456886528532 15639800459957903350 15746957419724367476 4998834717542889055 15776007945066230942 10637254019504115745 10611875932081698786 559122135454837617 5493791994324450702 1727475443473731854 10446555602523199443 4998898759814842140 2722911531237475351 9723001619658355624 16567918682340393897 12910079305169355461 7345640337491342181 8170726083253618380 9773798745722040488 1383591423457412290 1176345367793119949 15468886636012778328 275109644590836824 13072022523177644945 6550510395675452662 6968338390959833619 16383201755758337518 13209010568148162420 1676390154855683936 3878133638508168139 17194296355006373297 15473805605159610523 16505273816353845065 7256116849153133967 9729007395078788728 6244959395394879463 18050458259651538005 13682675349165967259 3860553689694613714 11008485597522871179 6004432012861256532 4791471818270531261 13472348783981724470 17052237820684825731 16101392612058580906 17773013623280029297 18000172731747639607 8833393106963220798 4111237767907801808 9053797642608088022 7793222264992835203 17535411109955370330 16178073462687066851 14556285205427224149 9670324519315119333 547504838577785379 7338397989593706656 327523626491080912 17099021728855695246 5027141032359991930 17468045594698250912 17891911617301951072 5945994527222575878 4267844418264010026 3371329565784077808 6220695364905464166 12274218643299469777 8748621852114529420 8939649239388191960 4786736944265400890 7569993240649835588 478249745429610966 7748741815933821495 7190235542334938890 5730882092369570369 15917501580601285937 9551525485899979544 13784525866700869451 14608046638742776947 10066196899022358371 2365119821287199028 18249247926026882072 10514965942539308073 603050137804975506 5324182139278958853 1171145373601440519 15383387676040240160 13522124859874114123 13600616637784436324 13777950571139143351 4625202707249214216 18145048288226964679 16067323767527760481 3149546417406933471 3159182766454122292 1582765855905391616 10232058538735257313 5327224882936999945 8236369558320184332 6064276040620131128 10892552090660665254 8255215107051167709 8984689645046886153 16426000221934609827 9797349655867498519 499373489139579454 10021701994909188155 4242252240836164427 10591462155770712110 17078105155992200462 13254410618921158000 10995920597284376794 2618242026071735565 2185111657305162259 1714976476968326138 8557677406366895232 6312027735399315613 6851962434128776394 13511188899810040156 17724537246493840060 6279241769278075295 12387530104353500531 5659007558830316808 36272628264379302 1288228812887940190 9775875118866633884 16454249194960200186 6100704425511114671 14073780027619089126 14707826144013865220 4579577399405584888 16915543612508696073 7962098544645918864 9700113113122677954 5076773485157955075 6850337766800971811 7891681605728697901 4687076264474847491 1817084531091301248 5749369812964890233 3010365814022089789 451498046846539942 2486582546270054425 10476373085053462056 16415970744107557841 14142780187506908381 12153313635990073774 12719689357408491558 18161313369869110881 17162258630559053462 8418651543763942500 5027579547208251437 17225787673864698545 7723833673480238158 13412135523656176851 7273633305030683311 16837434015607790513 4323328034721090426 2515150857660252167 16272459894839167410 1569112013502125390 4366048350590338063 2611905710211461651 7399466584955897392 4694213603978104600 4185666648493756908 10640802800992245846 4798675470039941579 12258108906135905581 12809356526630931045 11071761500753782601 14995716933661738323 14790835905219603968 4102852185950050242 778140113542827795 14593438201704866372 6902928700830468444 11312662608312331632 8058302826518272751 11000956324065478898 8071431634870948679 1492802529226186811 9659725709942572462 8023279804528491563 13522572882081857071 10844215910116697919 17521510172216783432 14371283772774977185 1680210063549108121 816929026332281010 5755003932988773177 4214980929361509377 16268459382346794609 3825855985810562542 14859291927118835683 11845418872531406239 9441901515804393047 2289559734133814105 5605429856342907038 12110850149182909543 7071099428808216626 17177358671864513202 7590062279595863205 17349085773685580006 7609892102800382884 17213368330057577459 8713785866792731241 10177714783120720823 12032153644086020351 8385496878449663164 6002472932274235513 3057076607150210869 16146815269473863291 18082960213383827926 7481644331783084436 17234248871844776140 1492763114109986499 1854809418355856816 11198228906773772544 14645255359606664014 1767274636303529015 8571112135193141557 8550099240044911288 11216931115882872792 16480838487448824098 12921009613842262913 2595053425489330592 14038985322781640447 17081593467853392034 3050240960063790825 14664766740139074268 2386853560551199672 551345289115784150 5757350562175572889 776018096613387626 7948685528801529162 4566521490455202621 10002790157293063389 14521414435983095173 237614272741514695 17655796812515529975 3258296026535602459 2824751515922126631 6098608963122595550 108090975247546799 5085841976848102175 7908420476774313471 9095093255418448829 16336754797449437540 16064949848307527252 1325231029155501404 5102739385750956351 3035670748377569656 10877872207851206995 17851588850462942270 12793096809428472164 17798429578103806764 14552174917999896618 15942088100512219727 13359290617798713661 16704264257124926450 17494439552127273066 1208769949369592134 16596775677026906203 6244835909934503387 14964500189520348004 17894721418732663868 16291080630366032989 6844184721388469693 2808844003518406295 2206243321856613453 15509286942181212357 9913999887312245077 986156995215325866 6820957535067920038 7833303611583107643 959176982238404574 11855461826659028466 2775366366347592666 15868658695953327490 3334098523580987641 504542520869452382 4889036136537908355 17913076531357086054 408187213351488502 7060279591436668057 24870928557444984 10355608621939599518 3497852384198226066 3000768518341390456 785164311698344747 8717419957205297647 5580338683799485130 8646070059599970911 15105064002471252647 6297544966991562307 8021184149171440731 168
next_genome_id: 10100
next_species_id: 7
threshold: 6
innovations:
  next_node: 11
  next_innovation: 18
  connections: [[0, 5, 0], [0, 6, 5], [1, 5, 1], [1, 6, 6], [1, 7, 10], [2, 5, 2], [2, 6, 7], [2, 9, 14], [3, 5, 3], [3, 6, 8], [4, 5, 4], [4, 6, 9], [4, 8, 12], [4, 10, 16], [7, 6, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17]]
  splits: [[1, 6, 7], [2, 6, 9], [4, 5, 8], [4, 6, 10]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5710625245840824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9748136985034032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.574784066038812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.888789741388398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9759478005957412, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3226700683163575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1422689310568486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2688171066074811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27599169798857215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08068096119428797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1291964382969164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1241145428926573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4687550520265996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.343080760092058, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.110627756768486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29922561439186635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9600735733828953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37970500634033916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6149547539136841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.758271847797646, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10523048445871457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3223741122693066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14763156277936118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4370585309416555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.252562358503772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3067464153057981, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5843092782970059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2746110946952319, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1822732003762553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569250994133907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.8493761166995784, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.5842125354154635, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4960477868552273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6843846003045567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.179191898431839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7856750409040634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8895658921851156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9418162367007086, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6992122358471201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.903542187034568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.035439165273727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17240883949154012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7405590319157094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24468998120021468, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3126070794448665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6538278245803201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6149547539136841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2103607623621784, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4370585309416555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.24237949007360213, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7329342163214281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.252562358503772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3067464153057981, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0524103242749567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5569170165942483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24404934210999019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.365151882767072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.752504647352282, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08068096119428797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0622984834826155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.92213219213025, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2557305022764991, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7869968380945642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.934974290980904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6745131898699928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345804080642373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.09339287647723182, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9115920250343053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7280608635287078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4246049407485324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.1855768049082696, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6590570300288969, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5901613340528433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.331193867594724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6260464533458228, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0756887006458213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10014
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
      - {innovation: 0, source: 0, target: 5, weight: -1.8372835602901216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8338363350664448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25996529457889306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.488490789535634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31114421144795357, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23084480599468948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2557305022764991, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5843092782970059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1822732003762553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569250994133907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341193056080103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5569170165942483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.601132446318879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2055575476642488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4659182149707517, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17240883949154012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1291964382969164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3247211578445096, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.95458207218787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.42444355021117874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8929624343069773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2912234922696406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9140428561460212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.182251787101847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7187927477528344, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3400271907020869, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.601132446318879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5987844639755877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.903542187034568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17240883949154012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2349648662289383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7405590319157094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10019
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
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.259756747513194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6538278245803201, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.365151882767072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4370585309416555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13436161824973414, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6769211371916204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2557305022764991, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8371817136309079, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4180509993786834, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0345816870941116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.652196276196227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0105917521853407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5800793145028633, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30890817460672026, enabled: true}
  - id: 10021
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
      - {innovation: 0, source: 0, target: 5, weight: -1.286935766548392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17109468696456556, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345804080642373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4605351787481028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9115920250343053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4246049407485324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2912234922696406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14426230934801595, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1007857217119352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4410182059293949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.449629018221419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12901800235448513, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1227718713024215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.179191898431839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5653794393533886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.029746409622897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7405590319157094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8746742772616852, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9600735733828953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.37970500634033916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6149547539136841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.7263199740926622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08322532687444291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1422689310568486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5569170165942483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7987696398940438, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4246049407485324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.6321949272468665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1692332176385345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9140428561460212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1291964382969164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1241145428926573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.22523416041335637, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341193056080103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24612131272945695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.601132446318879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5987844639755877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.903542187034568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.727569635993119, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17240883949154012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0894539407065968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4277003700236788, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3740976724443156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0723678041227434, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3800966266962198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0756887006458213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29922561439186635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0899780662470975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5061833201743098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0345816870941116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.008414857945958476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.610064877995581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4728829388694824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.81173014404142, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5214824027453564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6745131898699928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9107875318004073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.647391829264234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3567993332375032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3239542480537214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.383009368568405, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0782776447758804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9079218178466802, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.833903327321586, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2705915123492502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5214824027453564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8695116608393954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.949198290490841, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.954652049257304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.29922561439186635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2802880982408524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.275107649133141, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23071987998356044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9950654592551812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23314871857755642, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9115920250343053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.043355117381730146, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7280608635287078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4246049407485324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2912234922696406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.535207705194451, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.783271661792655, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9115920250343053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6307540622500682, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4246049407485324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2912234922696406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.12402694208475762, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2802880982408524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8198261710254195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.365805460431106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.4370585309416555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6384126580030823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.252562358503772, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3067464153057981, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1422689310568486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5569170165942483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27599169798857215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08068096119428797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4605351787481028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10038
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
      - {innovation: 0, source: 0, target: 5, weight: -1.2149898127926133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1558328849332034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6843846003045567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.179191898431839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3369212394261272, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7405590319157094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2531619158158559, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9115920250343053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9833094295274872, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7280608635287078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6166845559862895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.2912234922696406, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9140428561460212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2438754766425248, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27599169798857215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2948362826834715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1241145428926573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9932590704785484, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.601132446318879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0584858495133427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.7587629243690257, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.42881066100055526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1241145428926573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5843092782970059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.596275699785496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25246616440311553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2723789239864336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1998880457175078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0656792597371345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5566418644254456, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24979898854423704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23071987998356044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4410182059293949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2705915123492502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0756887006458213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2705915123492502, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2802880982408524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0023386731173374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.093644254075873, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.1422689310568486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5569170165942483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27599169798857215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.063621587472224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.337718558720963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1291964382969164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7058152141783625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5170397461713219, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5821672876679984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1001474452544389, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3921253026835663, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4739942867778011, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.647391829264234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5787610955415771, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14378668627302588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2557305022764991, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7717137495540383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.17308638998830833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6149547539136841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7583570207126773, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.01287283081190016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23071987998356044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.366216924880079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8393969979317764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2723789239864336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.934974290980904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6745131898699928, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1998880457175078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5610093028158487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0656792597371345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5067962232655012, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5710625245840824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8338363350664448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.747528529821663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.422271361162215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6545797055021241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.666009722031313, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0756887006458213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14378668627302588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2557305022764991, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3163636247574049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5569170165942483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27599169798857215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.75103838869945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.647391829264234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4927564906922541, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14378668627302588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10055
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
      - {innovation: 0, source: 0, target: 5, weight: -1.4728829388694824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4393612570279294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.934974290980904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08767332277179457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.417704810533766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4345804080642373, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4605351787481028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8436269036942848, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.929248176276141, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23071987998356044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6718953496046973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4410182059293949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7549283206205855, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.1892066885108816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10846197204918051, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.179191898431839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7856750409040634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7405590319157094, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5710625245840824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10013523573729174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24404934210999019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6374245076627127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2838038927212602, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23933033037886045, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6888034845371913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.049378049946260605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569250994133907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.422271361162215, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0756887006458213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8392523390332565, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.03091843700631984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2739662992956238, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.663241097057469, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10061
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
      - {innovation: 0, source: 0, target: 5, weight: 0.15826109412092992, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6204516353116165, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6149547539136841, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.063621587472224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.10523048445871457, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3226700683163575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4728829388694824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9801561143704933, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2595110671228711, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08767332277179457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.417704810533766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.647391829264234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14378668627302588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0004693510627100661, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9117094014823864, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6257824043561144, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3695338415868636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.5896528733995647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.748406728073724, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9322472740036689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8338363350664448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.811903234832276, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.047482242371579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2984740257483507, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2279835678892317, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8126413210683792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2627943788266154, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5817755811292635, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2817874606340699, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.365151882767072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6374245076627127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7007981661299371, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.09438752719375587, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46410308125432853, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1822732003762553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569250994133907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0345816870941116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.45921401039951504, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35903015947161304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0899780662470975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5061833201743098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4675236213800815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.008414857945958476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8949034668535233, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6723562810892877, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3479877999222904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.39179813585158707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6387610013501873, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.120404674953181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1625272913955031, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.31321430749474904, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4246049407485324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.2485900951673874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08068096119428797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1291964382969164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1241145428926573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2723789239864336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4888222671632307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569250994133907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33408898804231835, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6380042615358821, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3387075516848013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3483017678688315, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4411703338925086, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6038973602094028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.45252686053337876, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.341193056080103, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.601132446318879, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5987844639755877, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.903542187034568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.687619857723757, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.008414857945958476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2652463872047104, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07485756346088007, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.95458207218787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7280608635287078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6173028442299744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6293305387884054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0850244656997687, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26442262530926053, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.449629018221419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.956594863581679, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6843846003045567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.179191898431839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7856750409040634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9043317999555935, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8904603011637467, enabled: true}
  - id: 10075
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
      - {innovation: 0, source: 0, target: 5, weight: -2.1422689310568486, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4078397956477884, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27599169798857215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.836260271373729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.630437168955525, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1291964382969164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1241145428926573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2228020070018812, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.554860307988344, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4945904865145683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2201897918787976, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4728829388694824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.21280553159000926, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5214824027453564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.03105370159484707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.417704810533766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.647391829264234, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14378668627302588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8372835602901216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6119263215368256, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.28513652712275883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.605019071293976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.488490789535634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4288295109446927, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5508056120795564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.23314871857755642, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0972312112880105, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.19946063419710963, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24404934210999019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.365151882767072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0661183143269308, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2557305022764991, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.550340199812704, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24979898854423704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7280608635287078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1140626657633539, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.398311297319462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9140428561460212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44876889494745675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9063652827413038, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2723789239864336, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4888222671632307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.365151882767072, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.652196276196227, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3236937494651544, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8503593503823572, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8500600332273583, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.30890817460672026, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9115920250343053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7280608635287078, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4246049407485324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0023386731173374, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.488490789535634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9140428561460212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.011403195056024079, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.5337505314097886, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4160151101165805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.9617669435840916, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6344628676021906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5072647975853488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7555949109999364, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5211369745865317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45332845423267726, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.2802880982408524, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7384001621067042, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9406222358506438, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.929927241052236, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9140428561460212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6901028281571431, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8372835602901216, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.024249436449109152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2739989228987158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.25996529457889306, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.179191898431839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.488490789535634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7856750409040634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5926569336645366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04703724125324496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9789097263852746, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9115920250343053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1822732003762553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5569250994133907, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4545579626878076, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9140428561460212, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6997716453022957, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26262932791633886, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.891513449032231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2469745157566559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4888222671632307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5776778672048953, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9102760817919155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.7121470712972378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1998880457175078, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0756887006458213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0656792597371345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0899780662470975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5141138851004465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.0345816870941116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2676456071952114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.027324877907256972, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9271953226559304, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5324720322640354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23635233304954104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6284551106618648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4410182059293949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7015207644412089, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7107056078558032, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27599169798857215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.6667000012800335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08068096119428797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4605351787481028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4728829388694824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3335015566883571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5214824027453564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.21066358042513714, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5243473195249391, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.488490789535634, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.192915655384767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5474049840978779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5324720322640354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.691221085164111, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.011797582754433156, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.8303322458957303, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9786744052100739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4605351787481028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.24979898854423704, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9193774449389593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11030119891516668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23071987998356044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44876889494745675, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0945641240408666, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8281225963267191, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5569170165942483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27599169798857215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4488853131040402, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.949685415969228, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.037802897733421534, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1291964382969164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1241145428926573, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.6414161603153707, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4623039279376744, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9461282501637083, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.959215299207305, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.9707096177587684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7856750409040634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3226700683163575, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8219291107950208, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09516664388681217, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3104666240991347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2661926144458978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.063621587472224, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5187671246219935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6284551106618648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0725680997340939, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32962097932010903, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.449629018221419, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.39983298224952335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.121592008312463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5061833201743098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.179191898431839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.1174930415626108, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1438681979206184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1952942082153709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4728829388694824, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4393612570279294, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7816475959746771, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.08767332277179457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.417704810533766, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0044994860477990395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1008806457687135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14378668627302588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9115920250343053, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5169857839157148, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8102822283999331, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5844762995684805, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.179191898431839, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.201585516100987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7856750409040634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4594523995821942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2305572725673746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 13
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032, 10033, 10034, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9934
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9600735733828953, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.11813433987490995, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -3.0790632874810635, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.27184736934799086, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.9816202025334304, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.868660939035143, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.11456047259358894, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.0047129962868526, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.050022627093850885, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.1682300873612355, enabled: true}
champion:
  fitness: 10
  generation: 13
  genome:
    id: 1397
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4684422632280325, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.11926195782089333, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6807966574976357, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2068657127817808, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.809203526046903, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5808954957368355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2647622569219653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.173269528954018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.18581537582947072, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3267175973292106, enabled: true}
history:
  - [0, 0.029542853291831494, 0.0003152500606143466, 0.0029436917120478864, 0, 21, 1, 6, 10, 0]
  - [1, 0.029542853291831494, 0.0006024661696016713, 0.0036197136447162735, 0, 100, 1, 6, 10, 0]
  - [2, 0.12098257106356328, 0.0015461474362544086, 0.012363149420241396, 0, 228, 1, 6, 10, 0]
  - [3, 1.2490754327189613, 0.013700580037825245, 0.12474195885049763, 0, 389, 1, 6, 10, 0]
  - [4, 1.2490754327189613, 0.01250235766618695, 0.12428032379565342, 0, 400, 1, 6, 10, 0]
  - [5, 1.2490754327189613, 0.012500556039078443, 0.12428048921779966, 0, 500, 1, 6, 10, 0]
  - [6, 1.2490754327189613, 0.012982780564554344, 0.12427605715065891, 0, 600, 1, 6, 10, 0]
  - [7, 8.485428297688006, 0.0981518237083308, 0.8520882809085139, 0, 749, 1, 6, 10.01, 0.01]
  - [8, 8.485428297688006, 0.09018730419818585, 0.8453713925005627, 0, 800, 1, 6, 10, 0]
  - [9, 9.451315468066602, 0.18290510347093603, 1.2571597236344354, 0, 901, 1, 6, 10, 0]
  - [10, 9.451315468066602, 0.10797835822511923, 0.9421316606003421, 0, 1000, 2, 6, 10, 0]
  - [11, 9.451315468066602, 0.09606001613047083, 0.9403191034050131, 0, 1100, 1, 6, 10, 0]
  - [12, 9.451315468066602, 0.212249658851507, 1.2747374873896355, 0, 1200, 2, 6, 10, 0]
  - [13, 10, 0.46729371084258764, 1.8469144290256028, 0, 1397, 1, 6, 10, 0]
  - [14, 10, 0.2810603480291063, 1.3537102179839182, 0, 1400, 1, 6, 10, 0]
  - [15, 10, 0.3225348174056803, 1.2399612798997168, 0, 1500, 1, 6, 10, 0]
  - [16, 10, 0.5740511970766081, 1.538221004791402, 0, 1600, 1, 6, 10, 0]
  - [17, 10, 0.6138479591637277, 1.7626497029344548, 0, 1700, 1, 6, 10, 0]
  - [18, 10, 0.6182463021138919, 1.9741020215127638, 0, 1800, 1, 6, 10, 0]
  - [19, 10, 0.7344352433676852, 1.9942008800638582, 0, 1900, 1, 6, 10, 0]
  - [20, 10, 0.48807301955192195, 1.6684097740408739, 0, 2000, 1, 6, 10, 0]
  - [21, 10, 0.5442152668486875, 1.623998002123335, 0, 2100, 1, 6, 10, 0]
  - [22, 10, 0.8634908373550815, 1.9875209380093948, 0, 2200, 1, 6, 10, 0]
  - [23, 10, 0.5537125614105572, 1.8330781016466344, 0, 2300, 1, 6, 10, 0]
  - [24, 10, 0.31340076106589015, 1.3450302289695384, 0, 2400, 1, 6, 10, 0]
  - [25, 10, 0.67610691550551, 1.7147235883920657, 0, 2500, 1, 6, 10, 0]
  - [26, 10, 0.891167562030742, 1.8984101376803018, 0, 2600, 1, 6, 10, 0]
  - [27, 10, 1.0845811604925117, 2.277767119066841, 0, 2700, 1, 6, 10, 0]
  - [28, 10, 1.1606360608818604, 2.4639715353406766, 0, 2800, 1, 6, 10, 0]
  - [29, 10, 1.4165196167506224, 2.4594600107851585, 0, 2900, 1, 6, 10, 0]
  - [30, 10, 1.1197118528181642, 2.1683661138791748, 0, 3000, 1, 6, 10, 0]
  - [31, 10, 1.1708904976059697, 2.200174354314408, 0, 3100, 1, 6, 10, 0]
  - [32, 10, 0.8823552061143509, 2.0138203078852808, 0, 3200, 1, 6, 10, 0]
  - [33, 10, 1.1657438130169178, 2.1177531336066426, 0, 3300, 1, 6, 10, 0]
  - [34, 10, 1.106537637119478, 2.2656673507700797, 0, 3400, 2, 6, 10, 0]
  - [35, 10, 1.1152400225342747, 2.3546380312019513, 0, 3500, 2, 6, 10, 0]
  - [36, 10, 1.1687024337366099, 2.2351495296280337, 0, 3600, 1, 6, 10, 0]
  - [37, 10, 1.3303368400855156, 2.3940917979554244, 0, 3700, 1, 6, 10.01, 0.01]
  - [38, 10, 0.7994497766871537, 2.005238127159336, 0, 3800, 1, 6, 10, 0]
  - [39, 10, 0.9904547648161345, 2.2918119239549894, 0, 3900, 1, 6, 10, 0]
  - [40, 10, 1.140104761475051, 2.467527135246632, 0, 4000, 1, 6, 10, 0]
  - [41, 10, 1.2173298527276144, 2.367401099956478, 0, 4100, 1, 6, 10, 0]
  - [42, 10, 1.4131472005333077, 2.4835193955472326, 0, 4200, 1, 6, 10, 0]
  - [43, 10, 1.5292925344254238, 2.711863529130931, 0, 4300, 1, 6, 10, 0]
  - [44, 10, 1.3815922465949455, 2.3913782971806623, 0, 4400, 1, 6, 10, 0]
  - [45, 10, 1.6991460421701592, 3.0887611848809513, 0, 4500, 1, 6, 10, 0]
  - [46, 10, 1.3171428876425815, 2.7116380775775717, 0, 4600, 1, 6, 10.01, 0.01]
  - [47, 10, 1.1888705571226204, 2.527979725091537, 0, 4700, 1, 6, 10, 0]
  - [48, 10, 1.1737660442103313, 2.390547458888853, 0, 4800, 1, 6, 10, 0]
  - [49, 10, 1.2050347755563755, 2.3635570751750943, 0, 4900, 1, 6, 10, 0]
  - [50, 10, 1.2290408748227777, 2.5636266743085008, 0, 5000, 1, 6, 10, 0]
  - [51, 10, 1.0091521388045777, 1.9752304002413401, 0, 5100, 1, 6, 10, 0]
  - [52, 10, 1.1798670347212765, 2.2926308464367993, 0, 5200, 1, 6, 10, 0]
  - [53, 10, 1.3311251242380369, 2.6116158939467113, 0, 5300, 1, 6, 10, 0]
  - [54, 10, 1.5147768402823922, 2.764055416388114, 0, 5400, 1, 6, 10.01, 0.01]
  - [55, 10, 1.7455865131728567, 2.94472402483226, 0, 5500, 1, 6, 10, 0]
  - [56, 10, 1.430940714811712, 2.766285461711785, 0, 5600, 1, 6, 10, 0]
  - [57, 10, 1.4391828566512412, 2.7412122972542208, 0, 5700, 1, 6, 10, 0]
  - [58, 10, 1.6985440580172888, 2.632463415783919, 0, 5800, 1, 6, 10, 0]
  - [59, 10, 1.5932028822262732, 2.673397792710717, 0, 5900, 1, 6, 10, 0]
  - [60, 10, 1.439364761033615, 2.5436664412695364, 0, 6000, 1, 6, 10, 0]
  - [61, 10, 1.290418482067757, 2.5070095934849577, 0, 6100, 1, 6, 10, 0]
  - [62, 10, 1.739842355463533, 3.012312614661902, 0, 6200, 1, 6, 10, 0]
  - [63, 10, 1.338617037714276, 2.5933770897786523, 0, 6300, 1, 6, 10, 0]
  - [64, 10, 1.4487985263714507, 2.8434706617588428, 0, 6400, 1, 6, 10, 0]
  - [65, 10, 1.0966251429812328, 2.236023295837514, 0, 6500, 1, 6, 10, 0]
  - [66, 10, 1.5842379175929002, 2.6030934251846, 0, 6600, 1, 6, 10, 0]
  - [67, 10, 1.213769111629357, 2.296824494052899, 0, 6700, 1, 6, 10, 0]
  - [68, 10, 1.123572211763466, 2.2565216165592985, 0, 6800, 1, 6, 10, 0]
  - [69, 10, 1.6792932131828378, 2.8087798336642686, 0, 6900, 1, 6, 10, 0]
  - [70, 10, 1.331455582876395, 2.519163425017603, 0, 7000, 1, 6, 10, 0]
  - [71, 10, 1.1155649539490824, 2.1651937374894343, 0, 7100, 1, 6, 10, 0]
  - [72, 10, 1.154978346464776, 2.5722756145799157, 0, 7200, 2, 6, 10, 0]
  - [73, 10, 1.559815139481598, 2.6639833177161165, 0, 7300, 1, 6, 10, 0]
  - [74, 10, 1.6167730410675842, 2.8584408673409594, 0, 7400, 1, 6, 10, 0]
  - [75, 10, 1.7309150145664955, 3.0210908550402906, 0, 7500, 1, 6, 10, 0]
  - [76, 10, 1.5084592963913568, 2.712107656679987, 0, 7600, 2, 6, 10, 0]
  - [77, 10, 1.4123612411040498, 2.885344650778005, 0, 7700, 1, 6, 10, 0]
  - [78, 10, 0.8941149679806489, 2.160423103683513, 0, 7800, 1, 6, 10.01, 0.01]
  - [79, 10, 1.0079301798205422, 2.3422858278058047, 0, 7900, 1, 6, 10, 0]
  - [80, 10, 1.4581428963388807, 2.910764722248289, 0, 8000, 1, 6, 10, 0]
  - [81, 10, 1.2907199204670505, 2.54148823971442, 0, 8100, 1, 6, 10, 0]
  - [82, 10, 1.1407118800335265, 2.4941392186394995, 0, 8200, 1, 6, 10, 0]
  - [83, 10, 1.2771698458649914, 2.4500535757655246, 0, 8300, 1, 6, 10, 0]
  - [84, 10, 1.423174657120987, 2.504059594585739, 0, 8400, 1, 6, 10, 0]
  - [85, 10, 1.6112441067027665, 2.6745092107176016, 0, 8500, 1, 6, 10, 0]
  - [86, 10, 1.5830789240367042, 2.8997416545155836, 0, 8600, 1, 6, 10, 0]
  - [87, 10, 1.4124996048555456, 2.788492556879006, 0, 8700, 1, 6, 10, 0]
  - [88, 10, 1.5544833317287987, 2.845719355568299, 0, 8800, 2, 6, 10, 0]
  - [89, 10, 1.7634863120580826, 2.904047438479928, 0, 8900, 1, 6, 10, 0]
  - [90, 10, 1.2496911025291386, 2.2928281399753003, 0, 9000, 1, 6, 10, 0]
  - [91, 10, 1.0918286771391168, 2.297943826965304, 0, 9100, 1, 6, 10, 0]
  - [92, 10, 1.3511354805391267, 2.214680290584829, 0, 9200, 1, 6, 10, 0]
  - [93, 10, 1.2519857519542454, 2.4248336984526424, 0, 9300, 1, 6, 10.01, 0.01]
  - [94, 10, 1.1621074435464502, 2.356860690417936, 0, 9400, 1, 6, 10, 0]
  - [95, 10, 1.272101360727886, 2.2149626680040795, 0, 9500, 1, 6, 10, 0]
  - [96, 10, 1.1787080070568647, 2.4254179697209284, 0, 9600, 1, 6, 10, 0]
  - [97, 10, 1.2119979814299986, 2.4987288882857754, 0, 9700, 1, 6, 10, 0]
  - [98, 10, 1.8261461984280627, 2.7716239799447595, 0, 9800, 1, 6, 10, 0]
  - [99, 10, 1.4422096221150815, 2.6038319029211214, 0, 9900, 1, 6, 10, 0]
# checksum fnv1a64 5f2e26829b519b93
