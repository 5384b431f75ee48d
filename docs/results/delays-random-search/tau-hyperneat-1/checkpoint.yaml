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
  selection: random_search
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

rng: 17483445946037921710 3299849970923767045 4806432716046025614 11388952253192545518 5468072288216042412 6852667897474882724 8762670964775494137 16763433074504231833 4618658302014421965 1117198389956544385 15172460646328012732 11211441911532957115 15064422828078477145 8003221421977808219 15162888990128991626 14748403329336608586 413058128792905379 6248076757351989319 9727012629319311681 2511193983594666238 6446055930329787189 15552813205908428362 14091267240261472949 7955295943554346001 5492972784414474511 13236584137251072371 6039116360272932639 14545288877700064489 4862283895055611876 17741571921056248601 12882831713904160936 5830677622285255585 15847897271432030813 373668722835378774 9130784710294300689 13253656669747689417 9388164645096845153 11000201506234508612 7985060467631940638 1696802907963971750 9313367302268033934 15310661580853897784 17188089125407791067 6249065167567384578 5341506408716694260 16885439888545982996 8685836499124194337 9801579207709728847 16213232892269383733 6292003305932960246 5703653164341209519 13140593691838511367 14298843520647118522 17086683716493346605 7623993704350443196 11570844317025815819 17888933621754152464 4566676011259846983 9803158904173314230 3773005382108198817 13276935212699924854 14962791675203147317 14582923086629249032 10227267994070734464 1051542270848090655 7561726688421098832 10687514777407095687 18022755475014189792 10712508531435850627 17163455173817914041 7720333628192758520 12181808106961517110 18072089736411565881 4687345782071508912 17779005505724128445 10019041938253775598 2365332132377474879 16829808730124518064 2348421924287185557 2441640321731388831 11348408241366032413 10997130830487070503 16323350294531430616 5524395023350891764 12247532503888614852 5615392120990639684 10003648870371240793 18142748664384557486 15716330087816472680 17472384645383165495 7661784728099020800 4634720972123882193 11466148117888615489 560002180026182636 14893846875163106324 13645924064280894171 8556749857291355356 5968652490287313023 2199190514779142170 16727051497927724476 2762944633605136164 3819617523180816266 15732501269076381886 15248875963037209542 13285086543707238448 5545900609814845378 8022804127441482790 17414430674523230889 14772490779654411081 10981140291848872596 16959878995486862204 11570503382338137027 11573418941427354136 4340776162128231464 8771189816056607911 16375040039949708504 17195624339765548388 6663178768744540500 12974694172742549973 18374572383315365888 8914621707887921032 396079333742625030 467594223436691291 7612491128600850840 12392378806773781961 16453369112174479647 12046393896973425195 15356495302542696947 8086110450809684352 5097355089417642828 18247716757899003866 8554464614824021056 18028666379684393168 11313949592586262926 17563043925107889708 5809584197390990085 10593711813100852022 7048612534653334566 4817933687336983589 3246300297354935390 4746451054467992257 4248345920052719501 4727023238346282386 6492141012267094896 5470361743005871281 8436422022635165687 14672452394678337339 10077416964120970699 3743588180653058278 9719420675178833042 5123014704101616465 14689216625808202114 11994822335326272205 6648761237470092071 10209068773610576826 7264614684377664453 17274686729152178871 8556311724058452795 3845550767992751355 5549681121556364802 12777667147396812307 3962447742413940407 13330405026471138349 4488731387904338905 6774643974438967771 18000849991331096125 1004236885236087311 6131035332518129594 14641051794020664715 17036037464554547222 12561278256639624147 2267343180048103795 10774080721262789285 3594207769914014046 15080216320288550996 15545705752000053911 3998059124565511172 5795652651457455395 1064611506538297146 10577126384833011489 7708466715956901171 2342935862716955602 16162112238869515769 18140778219997756309 8999412737145996160 593195823704879555 16440886727031036559 13077900990924590913 1017121424669841091 15672439236441891998 3599234611309283742 5991991514922902126 12779932017726329071 7483935241351700780 1550476794433965662 4620427535895238465 17540473538154980260 15885442912125983071 14069406738997203011 9249301145001064480 12104771643344902938 14430578938878378162 1334640206221207728 1983761815670361870 12084275165905495874 5145281585910200823 10260213824611306253 9271181164234452715 15006886531866568918 7868020016085663407 16540543190115240053 12678803077537020302 3287421602794105090 2935364905175926412 13067024798613852984 10390935714234133115 3708235707876619274 4167800759802365034 4788403689807444556 7472738465116237659 18074758496237997229 5342198363607870570 7218194437887056920 8666990341405849932 14413469356256109941 11342340220277173660 751127776414592904 1592337050577279776 12246908192716920177 9236708738993067618 13038084214036950613 8751661965808816410 8589763904534637495 16934261795971745834 8026229665701977940 10942292948784830540 4313505859923368465 14687502015210367678 16580997691149798278 9028626433669741600 17111726590133275845 2558662558257326867 4487753928081235247 10817143764929872986 6342249626317211275 4631068354327155486 13884544562603989204 10001351450011988129 1062049941619764796 403135943480682288 4856471975181425307 6994790422106135586 14383729489628662860 3861245513992665616 11161598052186341793 6842915646790118887 16293525766635018267 18322337434598895317 10264589003973432 11166682359065535905 10575682098824107544 5798781249072910607 7894983082018055642 15312634752115399130 6642135785389472144 10702528894273691161 9907526050846024521 11755679815121614885 10350890295094842764 1766309675065323137 17589454968372471059 16120024749650458525 15006722726254470443 7881962284587496979 7621894065923403353 12029108099955087783 8515354761631199670 6987162252779631560 390273016417212487 3383080667613221889 8843862556534923528 1839105129023136471 452894056047604710 11911477359511575124 8525067406020427612 3649357346534456189 7367015836902018282 9858510904174480239 14164059605800381531 13337409493303345349 3992450858920490180 1592006951033930100 10436480531011676430 10267808583855917154 1010657084938219173 7344442826522135453 7163122071187673285 9308477999088688117 705809989593872094 11983720023469159179 4697490846034827361 13551024272013923327 1697654961876813041 3576051669782742160 13980236555428811273 5445782368441618955 11883865796196501918 9425353673623417663 4622909506474859927 6677381763994569945 13658381942484145449 864127970996942866 235
next_genome_id: 10100
next_species_id: 78
threshold: 6
innovations:
  next_node: 9
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19]]
  splits: []
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8096147807622796, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6303304728391843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14917958412738463, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9818150291030694, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9467551841492705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5886949912133967, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9411051557294314, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4957213369296807, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5221236997053635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8437607866901982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7400489720157812, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.02193580892663194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7095540870165169, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7300309460981473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8664283201813807, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6568513566854035, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17954904582094455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5214141466440922, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3058253023020763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6569405052074919, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.09754553297307655, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.35105628751369133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5645843630720018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9623245904371389, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.20832053809207518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31551740279712526, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.515016977316505, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8712823571649193, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2127398667130047, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.28280759148267465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7952165306704051, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8930012099106963, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12997668150299746, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21100588508831652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5607091690911776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5522397559401584, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9774154490154741, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25644471904172117, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8734852698465099, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2611119720781214, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5806683498075107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8549232021453785, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.497656947934106, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12160804723936613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28718741738230924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5351465089476954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7030252722299968, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9883260620551937, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.030478732465773817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9621323084569764, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.192368297454369, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9687506887247066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6074384693787491, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.32211878914845116, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5682856301838188, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3845114292377876, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8128892899015865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.514160443815906, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4143221153592336, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9250787599153709, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0825665699301319, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8588098499967594, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3816597182119317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6296559052201889, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5379928284411943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.815357984978615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.615242989143209, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6597471491898694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4647588459601719, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8295120166547145, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4944116475115983, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08477765721012198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13586400028491674, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7030322533293014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.36645649114796774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23270864919252476, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5459772573087254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.10143304898203964, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8551527159192778, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.948589561317033, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6505797437385024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7465864535190432, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09272997373258773, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19098518143663035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8022330014953296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2485306361657147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5527702624548896, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.596948584602744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4959099398236553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6626333902758899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.035858980103904425, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.31657552948818957, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23562354640792682, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.009697784031744483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.726324447108458, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.39235269788785954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.838394729455276, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0415122863481836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.33985651919969917, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7851608941690214, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7491140881554321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.41471672692078654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4922077798394784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5128822673688951, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1605634542140244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8897340740802677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32698681612178926, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4139757965874491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.434977312160451, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1727754545994844, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6405331140253747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1707772472784359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9896564466853355, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.768162384533426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06801782040306925, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8924453341615957, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13859775613906877, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.84339473233074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14368804213766828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5550377687590315, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17643379034801687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6118849171074465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.535927219719899, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2633017394067212, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11121844761577893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.44025040452803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6192142388421398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18003592727086914, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8405231815242298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5069480978405418, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09131078352525135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.46789422302137385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.01202164000592787, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8970177002319202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33677206896588996, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.12446664264122731, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6755802717645454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8103217389708453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9761376442287275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.024959540407670344, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.006121018328181682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4412995528088688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27566458618470757, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7780980578763905, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6435209159139073, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6602943836553421, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30175284138555436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16561033687908977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.645560905711265, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.08630505027891955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7518791264491336, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8092822361130914, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4291281903677415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.17137404617502994, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8493323190267403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44302526073790105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6042044168660812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05043745827946178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7519354887916023, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.909284892976808, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.28434499407760505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.48141547936556406, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4087694938328219, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7395040536507322, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.10503860689428479, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44149001062985693, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5503250983585521, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34075411921718235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8204405583337409, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7884490879859853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9008528852146604, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07404700989641855, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5582488539585972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3949176220895596, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7758310896833831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.042647645360426756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3198279292276538, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34361222948541004, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8779984311519053, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27370142117175056, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1415090169204818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2772109668354952, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42377606783320476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.09368237465127938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7779037372698847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8122019414184756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7096804510672625, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8797479651814897, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21820571116307375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.780398157030544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2611846223270484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9395627496566952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3793864055820415, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6500225537420243, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.034134446729982226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4480992490028546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5829041261737289, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7005362740301095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3845080849717877, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9955181565679541, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6396920395885393, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8430933675644245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5484308038698957, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43708195739873634, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.09172675109381667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6235788540180904, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3943537868880471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19870046435016375, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.37667400099336334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.31271540606510206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23664895326123236, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.05087291312086295, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30028683739801165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9434856847708359, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5030365170884457, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1048167754075422, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.061937170535572905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.02848230592520462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2597904100622004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18389857320284908, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.904585130243369, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7527134766719537, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8030752497186622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2517829365126263, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7072417043612389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40253011431745467, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24531627373932796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14797349249276448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9029915970490576, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7093343217990329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6494084786122243, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6508385659971594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6015051755908181, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9873394125000219, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.35693934583114695, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.36864010757156374, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.716153134174704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8648545257412339, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7227192843772496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22908684069255192, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6760330038438911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2995418325498118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6725451208534581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.720190072382151, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6119257789317873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8571963730856309, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.270721579618882, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6916188114330881, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.35158564717141005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49541261609752296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8543373977130391, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7725396187594054, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14819190153792294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.49869520924286603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5921918356640978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2094899749724224, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1775630921502891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1564379169513015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1833469131780694, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2022988675136994, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8441599950630687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3174759991387759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1138494171692137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.060763256863709314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.89126373215407, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.92413590284415, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0688207595362531, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5626929472014028, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6939927150005678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.399690332150503, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8444804550493659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3644010926281449, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22116656133962254, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5025281307681355, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.13930176930230576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1714960781462409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.60872968357913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18219256836863407, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5543615694056836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0993290881914326, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.207379057783309, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9894523401741975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.410462712629426, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3808139996784552, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19690251640874012, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4704380301180704, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5633059382263335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9600522481353966, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.940409061940922, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3127103372547535, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36135404576015495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3288782138635562, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5787134061117252, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7237686534467149, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30446927142425273, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5347224063071314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28331114347585085, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29951088705752893, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9027606855328334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24322660863697054, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7074786296352933, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15575090542601755, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.44083271986726213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.054992447047162774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4909977530699354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.814407323498485, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49348882723544363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7787919774165397, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3061884165594335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9416058778818772, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43177125899468494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.91012002976029, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.32789152023692814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6835840148530381, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7063265597527906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.06431903067379241, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20331799066193512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.028496636994820967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14539164173613695, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7278025317357397, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1876513392193475, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.18131813636723404, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9235937188317687, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6634549401072722, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.38031184843812516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8550082043502327, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3394847082908805, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5510806476429404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9694224228764754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21019540665722092, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4098207090878969, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.082391016912293, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4808419292644279, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.02065028144965675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6615203173257171, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5471553455888913, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7062474566171444, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9361230146994475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3257981629421445, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6458694893565087, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11990786382285723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12280750364870152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5835705998948069, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3395287621868748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19788376024396004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5120146327491166, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9433519895822584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3536988753360244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7351797425899245, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8131044414975179, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.004403013624718399, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24571104648035647, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5213984724013068, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8082753176215847, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04401126422711665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1750444340194215, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5249225180452974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6347155752584916, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.16796139934385046, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5088653901337188, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32605446002147054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.013225084642600082, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6458079507335344, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8671395739742365, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.783245695233026, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6532658120443808, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5897453798754795, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.40109325977609767, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6852888762603488, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8432506282806105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22134159794735297, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2885264226355453, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47869438517934015, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8514843600703224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.32400639098366546, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5618789761318432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6385492940193558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10273169376927682, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.21648864297328596, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8795279844139152, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8612402827944399, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.21950606497933478, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3557550744543141, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17162359110931114, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2877069309277067, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3185743049482701, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7063548321825035, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5130033649262706, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07487172603920711, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1834272773211829, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2714603735764993, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.0005705491941097041, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.010193526190100055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5396022536895071, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6918632153133693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.49646810880229286, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35366079075074275, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18726527452027852, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27535357043708464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.556348202790091, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9375232625000844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8527231086150542, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5019658732476273, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.57529504575488, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8381838505596702, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9095980126928671, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2543205640572239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16591714992117135, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.40165393473751654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5026032053818554, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7573743078683766, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4474265299795199, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.896055915113853, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.033370200323362686, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.06774812332787983, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.028852515497422404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6165054862374082, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5788052070294749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6906980086062926, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8968627585301243, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4393421287738948, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5452933726254359, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.47613605476739895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4346232548955977, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7546369210881416, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3522128591068652, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6172359578456117, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6032664632438578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.044514650068232076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5990611573346918, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40544552632171404, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2557169965585864, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8746794644172655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6864809945778734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9718690672559449, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7116631374604798, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9900570397837656, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27488705404974323, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7367482200000488, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2276503525916953, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9472454069334921, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32012200343002806, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2804139594267494, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4011373781019667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3695356550029114, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9322132174672626, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7861725907472668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.33837609148244874, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7010716114844664, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.16836853262519713, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6554465537888512, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.316680641288817, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13492632086796807, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.021003990880661627, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6043604415995776, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3454348171770729, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.33785070290108266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6060770044693502, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.43774734805360915, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.045183546665631624, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6888839194118166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06803053763187639, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8926241597415931, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9546343956183472, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8249986636980009, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5615385815254776, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.03983616108149235, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23899516580929436, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6818803052413942, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5954975331546597, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3326335912771745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6466691589266396, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7248674070979011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.026290775962376278, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7225872990311102, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6641103541117654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6304226717015675, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04459236726602844, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6951350233240459, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.24763789679420212, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10069322547970594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4862231975554989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21574282734352246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.907137912363059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41718753044111234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.028087150407653416, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5585270086120289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.332076836316332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1480073894936489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5957872979086463, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08854616093698886, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9645231957603164, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3544937898983793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6659714419660328, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04429483675291501, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9226179077998966, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1539150071570139, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2319340358976436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08392204955702942, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.26526424039524144, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3302288990784563, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5899451592866902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.039668626438792876, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9419941790255209, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23474069569204814, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3710900680472997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9592874251973955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6406603570025604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06288249471448437, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4177826330916956, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18077856669228765, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6341579038728391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9364033668811766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2806457696146476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.34175646814394667, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6591681299048107, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6194031205969233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1967253274848637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10021846656842848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.44533304510596183, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35614380370995424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33413143790818123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7579803329441901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7536839711030932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7403964288129794, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6365427860085924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9813377873256963, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9576247423870756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7333011780069585, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5898878622008841, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.992767859491082, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05169072340876113, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8503419963138077, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6100537749565236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7795916613147407, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5789499934019309, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8899985542705917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8194199000512836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4607443346654303, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9591238435605516, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.19619256470599633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.32324229687408845, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0902004529345537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5173993787988305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8533014966246661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.33278063336908215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2840502798246287, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.35555818036962283, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4911503856345141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.47836375217062543, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4714207032383275, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.204121881702247, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3323169078867012, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3414680879572467, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9604181760108124, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9437575025847185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4382135887251455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8682743464267078, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7581837863138281, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1923961069160558, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.49458177956526606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5059777170887221, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7544845411437346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.008517134944222349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.973337535309885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9636673440884311, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4599684094977452, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4218245360437327, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8123094449960533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.048162548883540435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7290524436074381, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6779557155342195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09890641009559165, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7385372614724646, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12195087237877034, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9866043435908343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5430820410837041, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.34953672689237036, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.22205417402719263, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.38375249540226, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7521522015323976, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12564108693591503, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6793522254559528, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.699905566953317, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.451799588692253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41588037558476465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6336180868120094, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9748042172014992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2831180995402798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5076058710413771, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8008280277647792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6541677255412222, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5420191621797303, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3192183549564991, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.898780555086139, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19727214621669087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8353267306387977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24778370055115184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8174984839203296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7632668892372929, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.060480769274387614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7458190975379051, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7720912404374285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21330554252979983, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6472227150918621, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.955736379967506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3411923578364633, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.47453961986364646, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6575719913809306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7910545481147819, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6003302828691259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.836416033988187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10942454195830731, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.35077317102676187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08749357356519227, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7630793285911395, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38546869486018887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.35839811239687314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8830004758631327, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8271897899552427, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9169747984539469, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8892861050139644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2684466840571984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4619412055153034, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6845493751600475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7986000924220444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06614639665888711, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7637568539327451, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6466058695581256, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2485203637777107, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1954705579800322, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22811789164426943, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23246419441467658, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6145941414346634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9569236303907058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4947657600565525, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18852307678801639, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6441972519884003, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8039722696865428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5713391534980168, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6397515231850872, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.596003550756727, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7866687203703666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2947785058545449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8616832108054919, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5074490238247811, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5493452747353631, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6313178760551867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2588416926311543, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2973640013478329, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.846647932350953, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5803976385860758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.859696979285314, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.33011545794048036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1539117323535244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15040383176663852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3695438211602824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7313699441855659, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9110757339040616, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9585657005333104, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4990451909605065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7679421407836191, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9904221948653955, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7411844598737902, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6240304626063042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1449153533540244, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8210509131756707, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3218280261242812, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8817362525209289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5246963879819995, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23639443189760034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8265082969197197, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.60296429809597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27384334298348323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6497964056822749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5886643441817327, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1525175210251044, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.27212326636276285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04616454387877833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5005248023463231, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.828979574058611, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7117479419258392, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2598374878320293, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32166541125730763, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8030581759590671, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6867774308526977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20579489236086346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5244158657164584, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26737798007918756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9895933148455489, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07417834581721383, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9925078171783479, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7122996997654525, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10018496003781197, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.04803856954451824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3508731256652249, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7900867870802744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4412067537109523, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8303337638737145, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.19537016046933342, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8437309312326073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.913068774738355, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3982415956523844, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6151324897121999, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6652871167535042, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6720196411172368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.1337382568901042, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7351602643179427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07583756483809379, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19390863310279838, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5436717984830111, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27053745830986187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.40296615339233033, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8659179566250423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3197529053313626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14672114835762895, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.727770390866902, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7964224783800555, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2989206000571727, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.739284363300585, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14096150926515483, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04481533994462694, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37864435644575156, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3238095139790409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31788752159839917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8416016964847222, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.46552130124804836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6228001768892084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4106827052094091, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8176411191163038, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7602857357322825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8384466308958158, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8763087754090795, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1809951932865388, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.26785671710151693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8061949183584873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7094948910370433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9955636058433877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0409394312245579, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8225104439789563, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9989538262848889, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6562315879354026, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.444497415924767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.015063152100018407, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8256831746536917, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2245125755456019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9403753003328816, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48995380217702866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9343200082092642, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4067635999807211, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3681232554748124, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09960119628532249, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.17254686792259677, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.07390447969232983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9507592240837297, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.24686179862653423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.21139083709219797, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2040494313213539, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8574548508673614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9484016851629236, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4256143426728196, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8002867546545289, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.24216867168871947, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5375398808010579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3951306420823082, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4937608335129886, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.34030502297501486, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5062385525868689, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.034496276145396854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.008019120502685828, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3838898532672519, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0048924624735831035, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9862996526501113, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.41122287373574684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2756035893503659, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.021571291890882582, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7909420907133811, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7372655500390768, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7458760527916324, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9508352917478671, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0435560361808891, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5228195417135157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5862659750072237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.014819584906099914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4559952168659136, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2876017414174423, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3768406771358077, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03559430845047107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0021537094826926673, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2641906527202855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5613365896741842, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8458863176981193, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5224308493009877, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3726281301710188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10579392576797897, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09932050739743681, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7541204521138243, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4835645153954342, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.19316302601045132, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.31506454800807937, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.41724298412229266, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2217883248035033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.572879975901676, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7417848784601002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1716945573723494, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.212254220944341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.658520412348715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20269410403044863, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8467387896389618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.42048216473676137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24101500066807935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.33920990280066365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7899645320629478, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.01697950046100427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.040130925641658655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9209861207210326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.22644403249317047, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6922587584756319, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7277080636609874, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9448885675788157, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3572492453160079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6259247379185617, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2188195303667959, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5160966536897886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6419771018267764, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11438167391812826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6745984093053448, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6589569288879173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6136222748287365, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.008436268273982694, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18952899718608252, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8913396103180082, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6188010515229225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14566529153214747, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25002794855821175, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6580225647602191, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03698289741018845, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8874005997399923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.03624026697438176, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2969582882643056, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8994449789067567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3752669790328462, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9945947345992934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30485971264302414, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6690495523202074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.531515645306335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6561699395580785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24547812350570886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9866655796413588, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5264181500685532, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.36259092130804005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11764028433807683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6834959184104294, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14119755318474692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3340315736428576, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1813873204430123, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3761287939965512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.42251704625116515, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9060810131857229, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7536903134090867, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2327402070516258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7159556496615178, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5688690411345019, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8930053246141854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6563116167237413, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6702901884857073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8930793060830824, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6001026522624011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5899601408487323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07648351227494121, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2366497143586006, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6368935468537145, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16534708631611905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5821554059680769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19077912895094218, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.521878461965853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6211205086743938, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.681399798220008, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9216862264894854, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2922094565600175, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.774899695992441, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.693518987858468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4833744118893326, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8932293101668922, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9826644431076885, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11770343606413514, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6510957542199673, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8916962061736571, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39836269375982636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7924741841365852, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06981289654900902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.42880019564178773, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7856424727174633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37810762522665775, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5895608402870582, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14623971056686025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.04989924872100793, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9253214131666796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.994165250778861, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8175314184378264, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3164722314015884, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6834703815530156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5017063022638439, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.41643165702958274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5611552680673655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5096782881530624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9164183649081592, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.15928121134273177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9637631571516296, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7057968225082443, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8178914817836949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.007502826296169385, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16590604509756868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.04484042364657359, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.14048630153166974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6469530970143065, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48133190806913007, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9662751620605587, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5806266901275803, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6018172886173476, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7989298071959543, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6526899401513364, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17522326713886205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20797045458091334, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8518530950982754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9973300094937989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6495531682030342, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6690079959974256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4530641137212492, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8945166756988445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12987230248327308, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37826057242143096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.993871395646073, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4192633264630323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5202286902049484, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.62038424356303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19496265346640018, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06073099756927669, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6923282244523212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7615494922489481, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23935949519681232, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9622647975159833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.515006659580934, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.893220009789623, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16310563345404017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5423490647033951, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2820031630555635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13517476589212252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4252723008796051, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6716246320678052, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7366253198081174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7025837207081023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.758061344524465, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16839820679855988, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22660460962670914, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0968927986321595, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0012942720196584823, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17570694421189814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.05728227334115843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21521929392080152, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9843613104722164, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2859038705826167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20040821987524637, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6201044579822468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8988928656647077, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8794237570564798, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20110809762300796, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1455421230165983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8556352571572676, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6309564193410961, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.742988102229281, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.162546090752401, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7391206084068025, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11813121317783848, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7624683974644468, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9038409955363771, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9183019665410301, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9252119615909282, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7500967991092566, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9690091952081696, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6885978226442604, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8356292393590936, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.656236058638062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7573923830270972, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8152099513078528, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7540359095203513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09843417107043217, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.44415716450516696, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7014566845208727, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5510563172821279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.08500517612853975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8662406369812403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6086060418356891, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6566216778882623, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28871376149448413, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7430282234002059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4129449911308365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.28724504055311195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5223569536853989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.010243304549989896, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2733019419687086, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3613243022675128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5604984285647636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9306012643950639, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9618548922882673, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9847588766788051, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5241461339368334, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1695203574634918, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6855745712850287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8175866317029137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6009597525938661, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.011153111599241594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5251633715242592, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.192414344835675, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.29110872842443425, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6512021424315975, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14673298019855463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7258824858339277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9411741183505795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4056951885994309, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2725238689833156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.40732682164508094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.583240596882691, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8582528927244351, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11274381321526716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4472423392815068, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.0022782028890520056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8346486440655665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8663148289472875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42222819297506975, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5544452621675675, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3647296999837617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5861701938405413, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.24756634031193103, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7552104863912814, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2817507023634491, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.019127930577835794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6784370520783005, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8052381933013346, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3782854896753911, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9288778927906858, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.43228895086697605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3753560676390726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6517490733783222, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7575100898149347, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6415330585632522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4981355304187467, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.934124241585814, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8933498825658968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25752609465492027, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7707610391569102, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7261620137473688, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.21346061884643808, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.042401937046653515, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22754793413826224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.916597013044548, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6000141994540209, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7263399894924467, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.006803438473376389, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5599470791907004, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7711988813592909, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5705793151732055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.20554310890322425, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4167161587911987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.315670280955213, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16262757374398373, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9021029341047981, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.30154309954574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4079989947872795, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.40684716396728127, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5037134620741981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32868351929565676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9933205860187553, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.37484903111583123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7096577453484023, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29511355660067795, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8113427581499526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3218573870373631, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.02362768920064595, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8304346197917127, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5516357610534834, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5911239213542823, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.669930726708704, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8591946525851353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6597210314678921, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8759441150381149, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7240402489868754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2992209603047167, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.690050353293781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8517723573740261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5145953476020031, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8288897803280764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48768415145982225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9380338736773262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.28260103861002195, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3744364085426788, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2815059580245469, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6378763158098446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41416761502447574, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5415018042378976, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.770580364111638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04485716569510889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2572773059003677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.670296707352092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5694597406620818, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6020367658572479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46314262167412346, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5664637696023744, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24838188250529125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.31121000392453224, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15676898215100166, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.39329394679602125, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.22327700465762024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7477826772666323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.152231652508809, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.16540858149557436, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7054003454447906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9997254117923835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.12790081013585786, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21289662985860458, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5121793818773237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06584713819413102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5803556267747909, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9071134054422514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5139148538208906, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5259985809624812, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.46076542352266214, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.091223351873581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12491058828929402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.387459860092082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8607852651108583, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5234449303815203, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7983663833457741, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2870931239474266, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16038787336080618, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09828718551618976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1227030329965555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4483930300694985, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3984960183471449, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.41211279607329776, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7162914296099065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3782303379509415, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28652974883089244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9341120641246514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.686985030574824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6820212856416275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07852658386922906, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49480836763480895, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.27352697899043954, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.23025471844170387, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5460897420618211, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4026455069041994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5420700557953251, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7097620200429369, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.44597003432935134, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8993182609810992, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.24236720015157776, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3549266860231892, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.794420211219153, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5700858045218806, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8730668822583127, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.45702149991081487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.35792128084207464, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09141434738619325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3602514118543081, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.35846223851614867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1406667414068008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9094701090463184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4110148601849666, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5689087926330869, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1778452154950163, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.318726630889985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.642120267416276, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4226380636891771, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3710832890662432, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.32161922632268825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7361425104544979, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6773515978325544, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8899123731279888, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6960219929615987, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22094891018772422, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3144652541976838, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.392447735956049, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5904818323176566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46885791065231497, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9012833242793359, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18034984604856685, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6100814579217406, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6101688215493986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02250884990552704, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5437346032841743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.44556704965555705, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.306797494896494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44400381874277595, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8683597089292296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43155960757676315, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6056445820726628, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6972588345429835, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.042864028724691305, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41806455407617915, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6737694564997954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.763044384191327, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5204740778088255, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9470127399062245, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21941116411097217, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.02334455269084601, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6486815374091546, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8239353730683114, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9034457287931899, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3006194642128355, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24545069343890558, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7519181096951899, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07524895216071026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7352011492282908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6794596835029292, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8002841573265207, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9459096585150304, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9258264641146055, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9144488841929908, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8655356635869151, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7537255397907849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09330794043368829, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08277542412320216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5798352482240348, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.983466238296824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22642044236374992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1312656475478502, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8686574418182924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6294283317691489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.018569119516063326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6215120479689882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7009636499679224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.49401743349432103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6896579660261188, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14907636968449323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7815949331114813, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4677765553146125, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9509064654793331, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7957757995674115, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5099128932788566, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6839928934250119, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.11748010624250504, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5385829490225751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3104382973520774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9633253522216634, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14113087091383525, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7767827715452331, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18643727317385173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42294845636420764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6571183468712456, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14554567954650044, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6509409759863245, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8050046401017348, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5431542629665262, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7936469466743696, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6911755865217375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5089280538831464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14210235757168288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43056139791113957, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6930619479349651, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.33073965350314083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.015217113575113128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8293263769210124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3595853615040294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9468643887451853, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6583741670431598, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.970799985628449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6371659604970856, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.41406598367183056, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9228236314598688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7329991599133072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03426078025825352, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9331981489725825, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6700349792577442, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8518997990325585, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32940916250419194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8957578194884339, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5902176288586745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9597240183952922, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13786401256596137, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16617880619157455, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5390454531386133, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14057075654718387, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20552194216453978, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6022914407770474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7345339209725894, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.862215399731076, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5954070862788259, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18504375763433467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2346662402082993, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5116567602089546, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.47807473685576096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04759606107855818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6667319382998236, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.042580986347743544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5918446428568904, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.976031218871245, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0630623650774591, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9536138909239593, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.058055365332795095, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0784310390892844, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.485262453119657, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7938639705972887, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.01214919693401506, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.563618567947032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09667617957013319, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17206945490015246, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9089112421351753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4922977433188156, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4609394279139756, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6496292414428149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9759597287422284, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.04944762333658703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3036518325580271, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6269050499196407, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7470772940356698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9571720469463374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.05761689862306141, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4972228774894052, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7954374847004635, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2693855920489585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10255890629703468, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5913633893478492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3390609733894647, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06400738060013822, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32228140647027437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30752101684611777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4628462584969477, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5632902017936425, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6939108176305671, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15319941137561366, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7963447926844764, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30543720139059793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9533198738166613, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7798226166028692, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40567785015067814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9100498409856608, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23220893109989138, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09379436745885328, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1228792312294884, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5961347362163572, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.02969388380093818, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2098310085766555, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5030313200526058, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.451622691786816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26032974495812544, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2649134378319635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16969215290034234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.536074126448493, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3604186828493612, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40980252950001117, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8425222341549508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.02147777109056692, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5997951357505096, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7307521843470726, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2817191407350834, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5766887682942912, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5235979118677847, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3410439150180693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.05593021684012078, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.66381170837126, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4282698167179855, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08898885712607263, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.86351899782885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8070197799168368, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8942415602159308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7768855755060662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1448429802519262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8237713703778746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7924927820779148, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22485732364400524, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4910311520909929, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5743820410075104, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6127010229258927, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3690564347123626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43900393857128117, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5518874519044241, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7066498976163222, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8717407516226054, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9723534807597167, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.053315441029787136, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6993209132783056, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6172604011206735, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7664156337937824, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.1957680010856968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.12460607266507862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.48779843519565724, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2359779513345579, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.36669922741329875, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6703360944369658, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9996823165064099, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7446058135283675, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22163567363039727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3440656259723729, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6540100887947968, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6287014064525662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.625556142643362, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9527500362551744, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6557005395724924, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.013843972438650987, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.38152161913699767, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3831749970518499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9566026489399966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24672369197457678, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1282749932771976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5615164872439216, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8212204754119754, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43166606952465236, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0409715323716231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1634566339556831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.604936659406335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8159547228231978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.30700214270003423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.198595857576491, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06939473281140773, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3989702880752273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46118661100502756, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7626603229436089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3613357140663329, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23192657556073226, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.978394840000901, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9488153621760811, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7446347660107153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.639564493682302, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4820139462218409, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6949597695556684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7679649622310449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.29189298192486346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3302501580361892, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9305322117498809, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07940411689121185, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3313894198637075, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.06837562847952183, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9818838638870937, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8357935742099751, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11007784786427122, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7518026322428017, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4797248834130716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.506912901448765, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3499330608594806, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.027646690045613598, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9029132360476999, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5504967599020896, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1629672082210618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.39243599909120896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.820075471951055, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9960261530280865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7386353915537147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4560938500316325, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6714102504327331, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40965909648373144, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.23601470432080673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.28313981483392925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1172634789811422, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.647418944183046, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.01961466207535323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24420513287118917, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9336290040487691, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8365879733724821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5703914715158642, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6439040680626322, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9358522821997475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2055953085929858, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39054332691992943, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6141436770335156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5929061157794984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6594200715759755, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3071183097852739, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.384354285013647, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7216709724421391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6757407807547025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.06860856286275441, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46936624853884146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9577298637678904, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5236916890117127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.29102321020918165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.857591842600314, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8821333097393074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4397435355885606, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.40322420348012966, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5064453389925265, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.814346222518326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39931310410879806, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4035287083071697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9630438812583928, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5734896592108214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5386196846661961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10408403721824588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12634640895648874, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2622208281431435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7914691494568438, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4712541997372939, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13057650912941687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7028546068577695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9564645217716268, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4636539425392592, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9383605261275338, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.18882291310048305, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8008939590502817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4883042950072045, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.219722626008805, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12507504065740527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12351278804630028, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5054050164100929, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8920126338384882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7549263222390379, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6670419560643879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.18915129845966372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9771507769393524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.41118356878913276, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20984119795044776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2773329392943693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6857537447780162, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3048535313713068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3017660587426192, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3776709532202207, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2831923012166915, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.053080364224453724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2957261579676167, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46834331213793523, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.04256809031021436, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7017539879272268, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8970316159192979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4563908978722411, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.871634525943979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09451247505490468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7413452972045647, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21827144991560377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.09160200415236286, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.388396954972976, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8823296855601814, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48222760629996, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7036079873212404, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4332292251058729, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.778271872096647, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.25521018460747835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7969141829340984, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19583612258279204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9473665536855602, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3190570501559691, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9216889027678472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.13725837807545438, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6690542356071614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9341194837556708, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6085520192516496, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9208044382870892, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8942039740118628, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.975724296888673, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.22654452450079332, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5775564017492447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.05183068371406829, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7775205731367556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15083680226950857, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3313480390003438, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7610839259792552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5907199176907285, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7198540838070124, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.37857523982767494, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.665062365293978, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2020101180130487, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5306265176479756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3360104728637865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3909987471583525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.314220318437477, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7669440418951388, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4967543324294825, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8561611270379947, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5804181870715734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17394294090906737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9590031000909187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7946794223356577, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.717117620746953, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6961939835540143, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9920101165881492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9058729902469207, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9252947135115901, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09100223329878676, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.30884407815861636, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.608241499122214, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2893502339184819, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8473514664107478, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7071760117151906, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.011024851696094906, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2989925049332367, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.954874322420542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47650707366900447, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9370452387500054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2614509957526938, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4947473905910429, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4841691137569739, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0923574775947904, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19700173633519524, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3284617175901532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3918208401630314, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6360076013987515, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5839108958122672, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.038717097439974646, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.15252975686767378, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3788637532422212, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9052266751446243, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1390841615375069, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04442442596655094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9352724633612881, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7159484036606345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9389222010888973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.55377250603373, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1978055807133836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7971099127465266, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.029047554008730048, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7357076410592929, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.644988702602012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.34053105876728096, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.10479950617563194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5280298060427717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2648201819592384, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2213873367493293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5300802714925985, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6721970603397727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9158547314345338, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4451642720859297, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6601358878039616, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.24161030382740623, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9090732394416388, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3705192257626171, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9761164078924816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3973684455830344, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3186944047812861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7457959793992179, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.35516688046975387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4000568500813353, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8650545082946917, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13136246573871224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8540393695594459, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27763171420654187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.10890433591337234, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4379048188435186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7172047525477185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0617825004411936, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.14296405981877025, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6537663156736466, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7140758299905114, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8201333003597351, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.19115064411325178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31094909410536364, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09514822906186637, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.32593641814549024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3660856877433343, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19662293534352648, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7648883209707042, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.49732092599565925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9991332091171936, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13756821477814696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20667369110814704, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6629783041557464, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.715484894850487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9715364109065447, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04215974071791795, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.857928157667271, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2041116446934239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7382727342557398, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6576163530167349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6891140998282665, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9661650926282461, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.889756510411527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11513604707944869, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11251059478617043, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.30834680716849183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4866355960486426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7449199031578648, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5251340804351043, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7086036146057237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8165963432079986, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3827983469217937, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5726147443128815, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6683141706834197, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1813594083093082, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8217333916442577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0536809784518717, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7479086542939193, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.626439504712732, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6328959608978211, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7473531346218341, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2717662569667685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6483526307695846, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09310983164307896, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5362487213305167, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8955982640393865, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.39277657520483933, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5440220308434804, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7451502193140509, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.05803632878967213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.65215568721696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9376574406477192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7545118788123233, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3443045247372434, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20004702549941022, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6570228657728512, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20076520270989984, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2866049079115496, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7489521591653643, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3617655762757219, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.26405148387027433, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3171057157971984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3696283937524871, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.519858197947239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7336988292178257, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7003850614242153, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7426232435753919, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7774211253850185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.527355458227138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8724432163078999, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6533004243678397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18257479048613812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05895785517853569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6396670052079851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5834083147098625, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24613640451348417, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9853036223297227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7945030385444696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6496738367392929, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.14081400099871533, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8063055058090449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.35228862606768874, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.25352945187242293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5173168017762508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3514563826688408, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27870543911933887, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4636739217787418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.46810024725839927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24415323119226318, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06991791287483284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5444721162997499, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5202458089157997, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.40755225261626293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9330798584780691, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35700417012156116, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7610570151305784, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6093608259741676, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.45632486903379577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3400393073885515, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.16492059855821517, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2042139355799717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.33932934068383114, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6608391230167265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6813185233846595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9901128543663529, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11403798785149188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5239265037696761, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.06100043725656956, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.33051091689037304, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.007991468288947035, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12640786619798106, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17836647960769203, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22592257601993238, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9732382430710429, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9015299611983583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1181379792803614, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8366097094003833, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15092794021270572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.82040866786999, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3827437949808825, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9540832923709781, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42942968380757174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.767670624502903, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.43347407230522483, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2770765750312225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45891873438871533, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.13487105937929234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.43240193196220966, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8142592080343061, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15209199785860616, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8858061362587959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8377112410644862, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.49193713061326094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2817329116932412, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9671498943972938, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5694082241321141, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8714694998889343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4265772437388342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4253116185754613, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.550689695900771, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3246784020379363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4139620618682356, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8471234910695233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30077753802203566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6051984956117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7466647074803154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6527774120751826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.46652700531657376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7493199103542447, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5014218125935135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6950603103317095, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.956362797526989, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23841950227841946, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5651687720762653, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.624866088931711, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9178753162653421, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5214936817978153, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8271752014458817, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.33394027436635376, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10605124198301974, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3959781361866188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.602612868759943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7086659993517974, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9512732741584158, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0907768416246193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5963209373713878, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2608333581551461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6032450198725061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25305490548205545, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9829620844995226, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6005791979528146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7154020521076814, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7348010802737015, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.08788330116482768, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5225893057673543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.893894546132489, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6314435667858118, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9990894316554044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5170824163137675, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2892407773908201, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06850558208448976, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5559683993431133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.946696981105148, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0683849125699807, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5386545228371802, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.05536929343628327, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6171548367952557, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.28027430610890613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9694479123164559, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5744968630953979, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36657889031912805, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5438933088141764, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08397064500076445, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.051866584941357985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8926688023117024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2682007995648539, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1907851669579288, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43890525702699223, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.12891298636224802, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.010809329951132485, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9995909819362334, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.002877435386178462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7454873717400698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5596791586115408, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5577448648454939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.17122266618686588, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8701118606649709, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8935430630979628, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2898973878827338, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8593813050164174, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2917414149974671, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8757297892177545, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8777865855662814, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3238444104654423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.019687971944836846, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6848261754530045, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9525386388891637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5014810168054558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6183327425922065, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.06018215449106079, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09139350217528475, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8351099711002505, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3596912382929198, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7382680703591926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.020986364477724395, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7823522075310156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12271237137911917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4465657191030572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.09704235246644055, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4532999492259737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3934462135095347, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.029878595378931116, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5846570245187965, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6978407859972406, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11646192820703782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5126270577946153, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41614848641791924, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3798460587191259, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6617772702615217, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.35443693994780245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5840236358767463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17663070792219449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39134448533060917, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6403064797412015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0014650022919879824, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7170897665690579, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.17808991352434256, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9458516228287985, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.44370811815220246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03692239028078026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9932613940558146, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04312332268534802, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.903484998112855, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.861765650174334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17550617576050875, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.48854467446737027, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5199390469192617, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25380812431185995, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.43458131677309786, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.01207366894387385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6822024565368152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8690353203637615, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7770158758887382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3601404008867266, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.15314843736373862, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.07120462727799093, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5737771822126347, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5462532272008018, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07485673256276892, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5278426165971266, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.615122322603725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7710794586587983, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.871297302437223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6576681361637868, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.18843272829333024, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3347757398419977, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8032243707749982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7190389910197845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9884270712511847, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3290563462995606, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8877597195377238, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14784201479578485, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.818443345295162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7485123728431007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.09754358713284117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7056687255198715, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9488860726109221, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6702879232637551, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4570207717323591, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.16225274553453106, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.48949556440955, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.38452375482117906, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4215188062296624, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9768242570564414, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32408368962736867, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3109602981720869, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11193946113340059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7284281974164017, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20088996681384352, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39479667594916523, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7396004984265168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8545274472033977, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.858796601116065, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3695975268635463, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7526022373586194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8517476182297194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05352832378541983, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.47766776744763173, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12317806540050613, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6522393570194658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4767817507411898, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.41832955532163507, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5639921658094005, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7143175224226033, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06886330578965771, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8699833183484256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5938403478279206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.01102414087841841, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6577551392495797, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.34745130067309016, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6060041313854898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5220804056964727, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4183855120486366, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3296231473264777, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9372858520580374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5350297865101141, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3754072839802991, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.15475952170022378, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8175647185455137, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7096120953062548, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44502831935551734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8875277875071272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03823514992297339, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9760989047245765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1915149017901281, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6000745237732794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5187936016089525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.014979816424254278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6885702074380864, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8921332065055245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4615251213046585, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2044829990836312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17071823109322426, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9381745701517654, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.0476330016935782, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.455920095582351, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3479257156547195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7885134912575242, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3442655732499482, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43741969105759093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.562362468068317, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19599189709717146, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.35901711313734475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46735588527564986, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08568977892975549, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.968425913267424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4517396437800989, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.09869244290322476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.32012339201995754, enabled: true}
species:
  - id: 0
    best_fitness: 8.707510364753707
    last_improved: 71
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10030, 10031, 10032, 10033, 10034, 10035, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10053, 10054, 10055, 10056, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10086, 10087, 10088, 10089, 10090, 10091, 10093, 10094, 10096, 10097, 10098, 10099]
    representative:
      id: 9966
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.6544779209483851, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.3320667308473775, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.843778251588958, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.30460012779302326, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6187402927883858, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.34706634351814714, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.47458317348979695, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.017759413019269976, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.588431427395635, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6918737737499907, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.2932358209774648, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.07791125656874986, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.042827028102237374, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.613425497852391, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.38435748235710854, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.02513800932567345, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.03904806767524405, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.9383452725675205, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8501308289221727, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.2990401407278378, enabled: true}
  - id: 1
    best_fitness: 4.5850131135651635
    last_improved: 10
    created: 0
    members: [10012, 10029, 10036, 10052, 10057, 10085, 10092, 10095]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.031168975655728293, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.3058180878784771, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.22670689756977103, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8025149439745642, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7593819715154242, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6278615726460022, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.24116278480867326, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.3729625266314429, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.24273603374606956, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.40249162487583146, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.22882473178174978, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9300578979975513, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4706977362417746, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.7311636396730201, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7362563185000004, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.12251207117629348, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.8175949040957842, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9230748226207601, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7083158512855317, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7347615174773252, enabled: true}
champion:
  fitness: 8.707510364753707
  generation: 71
  genome:
    id: 7108
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.42964557569682804, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09703584992916348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5707737196613871, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4732908028191698, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.01779172967620446, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8821775436888175, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21009246869848064, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3657642458662478, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42872913478943353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.649409425841097, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21031286533407534, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8847830874470681, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.673672647746205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.019731781089500577, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5899096225054308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6429757505692275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2719149770663194, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.36536871938184357, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7260206100931872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.234432537081682, enabled: true}
history:
  - [0, 0.05378098302763967, 0.0007863593947814405, 0.0055573650489358015, 0, 51, 3, 6, 20, 0]
  - [1, 0.0033768203620571507, 3.586436654313475e-05, 0.0003360599715185551, 0, 197, 4, 6, 20, 0]
  - [2, 2.1888812879258683, 0.04522947907851442, 0.25211291037546235, 0, 250, 5, 6, 20, 0]
  - [3, 6.015666347820779, 0.10871210467960075, 0.7316701479855138, 0, 398, 3, 6, 20, 0]
  - [4, 1.1466356701120086, 0.011554285316511625, 0.11408246314853207, 0, 401, 4, 6, 20, 0]
  - [5, 4.457469747777178, 0.05705323383788592, 0.456687174403193, 0, 586, 3, 6, 20, 0]
  - [6, 2.4332776570535444, 0.05440442429980439, 0.3060379473795399, 0, 611, 3, 6, 20, 0]
  - [7, 2.0000173221761846, 0.020079680971468773, 0.1989917140511015, 0, 751, 5, 6, 20, 0]
  - [8, 0.5820024315591936, 0.0059664056314694255, 0.05790093743289539, 0, 855, 4, 6, 20, 0]
  - [9, 0.013701681838522956, 0.00030204671943638827, 0.0017438037264015812, 0, 939, 5, 6, 20, 0]
  - [10, 4.5850131135651635, 0.04587498039001881, 0.45620057881664094, 0, 1013, 4, 6, 20, 0]
  - [11, 0.12098257106356328, 0.0013917274233392362, 0.012082721625256192, 0, 1111, 4, 6, 20, 0]
  - [12, 3.7344462321925107, 0.039566487977639356, 0.3717164160225913, 0, 1255, 5, 6, 20, 0]
  - [13, 0.5255219414697188, 0.005340983072884165, 0.052282457079435456, 0, 1322, 5, 6, 20, 0]
  - [14, 0.15796248880149907, 0.001609084762814029, 0.01571508931924521, 0, 1400, 4, 6, 20, 0]
  - [15, 1.98624654419647, 0.02151923934303581, 0.19813665431087357, 0, 1517, 4, 6, 20, 0]
  - [16, 0.0005322315767846044, 1.122351530286186e-05, 6.28787703170662e-05, 0, 1649, 3, 6, 20, 0]
  - [17, 0.6657674653553556, 0.007428949854710121, 0.0665285776412393, 0, 1729, 3, 6, 20, 0]
  - [18, 0.32943643133133327, 0.003574312782071376, 0.03278508002303676, 0, 1898, 4, 6, 20, 0]
  - [19, 0.7506395046283802, 0.007552732464597486, 0.07468408652895393, 0, 1900, 5, 6, 20, 0]
  - [20, 1.840321181423005, 0.03087427883063255, 0.2040943581359736, 0, 2020, 4, 6, 20, 0]
  - [21, 0.4697329121906151, 0.008317669404800623, 0.05722177844183403, 0, 2186, 3, 6, 20, 0]
  - [22, 0.20075704356148033, 0.00427438794655095, 0.02705149640932079, 0, 2259, 3, 6, 20, 0]
  - [23, 0.5434197621139265, 0.005548787149105233, 0.05406686285865807, 0, 2301, 5, 6, 20, 0]
  - [24, 0.02432155722762791, 0.0003114741653659165, 0.002454737954213387, 0, 2422, 3, 6, 20, 0]
  - [25, 0.11793731359769473, 0.0021580048692839966, 0.014336552648051107, 0, 2507, 4, 6, 20, 0]
  - [26, 0.009768052136056252, 0.0001966540712040344, 0.0013145386409203826, 0, 2695, 4, 6, 20, 0]
  - [27, 2.976726502383042, 0.03267977154098895, 0.2968911012940596, 0, 2779, 2, 6, 20, 0]
  - [28, 0.25307930948980484, 0.0025318330920258464, 0.02518096954190561, 0, 2802, 4, 6, 20, 0]
  - [29, 0.0006732107976560164, 1.1017457233371551e-05, 7.86871032568819e-05, 0, 2921, 4, 6, 20, 0]
  - [30, 2.5763546708142964, 0.026355111700060486, 0.25634165781142176, 0, 3015, 5, 6, 20, 0]
  - [31, 0.616307464271424, 0.006422620180001536, 0.06132461106653182, 0, 3110, 5, 6, 20, 0]
  - [32, 0.012509829615553955, 0.00016048840861741863, 0.0012673225439831558, 0, 3276, 4, 6, 20, 0]
  - [33, 0.15146725913640952, 0.0018373227707674687, 0.015349078069651481, 0, 3320, 5, 6, 20, 0]
  - [34, 3.6666337960548043, 0.07454291265281561, 0.44035990054772717, 0, 3447, 5, 6, 20, 0]
  - [35, 1.2833216777256289, 0.014511988291112308, 0.1284128969250738, 0, 3577, 5, 6, 20, 0]
  - [36, 8.248208670698318, 0.10562286520866783, 0.8342585654382801, 0, 3658, 5, 6, 20, 0]
  - [37, 0.0579915708445069, 0.0007788379116958929, 0.005890002716227551, 0, 3750, 5, 6, 20, 0]
  - [38, 0.29604008479087407, 0.0033785833967555296, 0.029557835297818035, 0, 3837, 2, 6, 20, 0]
  - [39, 0.3156177595187825, 0.003324071115612973, 0.03140544692192772, 0, 3971, 4, 6, 20, 0]
  - [40, 6.238553585396507, 0.0626953684381877, 0.6207040733866473, 0, 4019, 2, 6, 20, 0]
  - [41, 3.2956695962112703, 0.03849912765862282, 0.3285701662816088, 0, 4194, 3, 6, 20, 0]
  - [42, 4.885130602728319, 0.0518988258409516, 0.4863731829129022, 0, 4206, 4, 6, 20, 0]
  - [43, 0.5023833390043457, 0.007439350275611501, 0.054534904749703135, 0, 4340, 4, 6, 20, 0]
  - [44, 2.0604073074405225, 0.025262840867226508, 0.20949177931557364, 0, 4444, 3, 6, 20, 0]
  - [45, 1.631564433112488, 0.017217027915083373, 0.16237304850739412, 0, 4575, 3, 6, 20, 0]
  - [46, 0.05554650874163303, 0.0006020833709071568, 0.00553150528519873, 0, 4601, 5, 6, 20, 0]
  - [47, 0.07258954269434682, 0.0007523248132217418, 0.007221421856942418, 0, 4739, 6, 6, 20, 0]
  - [48, 0.14646949876497617, 0.0016225097555310466, 0.014596766345069291, 0, 4874, 7, 6, 20, 0]
  - [49, 0.3154927167546262, 0.004247056053622884, 0.033097458900120516, 0, 4944, 4, 6, 20, 0]
  - [50, 0.44920314568052566, 0.004793826542303388, 0.04476141853555679, 0, 5044, 4, 6, 20, 0]
  - [51, 0.0036824211031763754, 4.3505489216803547e-05, 0.0003706830564353871, 0, 5138, 5, 6, 20, 0]
  - [52, 1.108617447497339, 0.011199650648746553, 0.11030038904769172, 0, 5295, 4, 6, 20, 0]
  - [53, 0.7385822975303461, 0.010900912867203238, 0.07701426694063769, 0, 5326, 3, 6, 20, 0]
  - [54, 0.0037621255073640144, 5.658516739204916e-05, 0.0004024537189816933, 0, 5467, 3, 6, 20, 0]
  - [55, 6.151947325446111, 0.06656120337744154, 0.612572178983209, 0, 5552, 4, 6, 20, 0]
  - [56, 1.1423206580852723, 0.01878749424750904, 0.12941630647895128, 0, 5658, 4, 6, 20, 0]
  - [57, 0.6976781290935729, 0.011869766476807111, 0.07618998269798744, 0, 5765, 4, 6, 20, 0]
  - [58, 0.2977544320256139, 0.005835680654947589, 0.039882930956007985, 0, 5841, 2, 6, 20, 0]
  - [59, 0.18308164643214234, 0.0022253961758713424, 0.018539391487096882, 0, 5928, 4, 6, 20, 0]
  - [60, 5.720454304976205, 0.06162903927342729, 0.5703190657615409, 0, 6096, 5, 6, 20, 0]
  - [61, 6.702660028299521, 0.10361216684424139, 0.7163718557818062, 0, 6132, 4, 6, 20, 0]
  - [62, 4.497666329042671, 0.07192419492631888, 0.5085085962033209, 0, 6238, 3, 6, 20, 0]
  - [63, 0.0021099555957281367, 2.3919792377765486e-05, 0.0002105319482738451, 0, 6391, 4, 6, 20, 0]
  - [64, 0.0030333751362957686, 3.123002216781625e-05, 0.00030176531486731187, 0, 6401, 4, 6, 20, 0]
  - [65, 0.22463014142563592, 0.0023054339500935997, 0.022350675614248198, 0, 6586, 4, 6, 20, 0]
  - [66, 0.010496802507124502, 0.00011361399704458171, 0.0010449144620485794, 0, 6683, 4, 6, 20, 0]
  - [67, 0.01504851727318372, 0.00015774872276152398, 0.0014979899134924337, 0, 6701, 5, 6, 20, 0]
  - [68, 0.020210319673571633, 0.0002907329454260029, 0.0021629544816811814, 0, 6815, 3, 6, 20, 0]
  - [69, 0.00023206677147115054, 4.9708115832758465e-06, 2.823467457909999e-05, 0, 6945, 5, 6, 20, 0]
  - [70, 0.9693310434565323, 0.00970033051164341, 0.09644654039065097, 0, 7092, 4, 6, 20, 0]
  - [71, 8.707510364753707, 0.08910373691744437, 0.8662803591674019, 0, 7108, 6, 6, 20, 0]
  - [72, 2.002624972536748, 0.0348992581120885, 0.21921869305858252, 0, 7291, 4, 6, 20, 0]
  - [73, 6.063764571305739, 0.06068171743612309, 0.6033325858191566, 0, 7382, 5, 6, 20, 0]
  - [74, 0.0007599593018249747, 1.9659382150938504e-05, 0.00010852522782960469, 0, 7426, 4, 6, 20, 0]
  - [75, 0.18308164643214234, 0.0018446258841532178, 0.018215265149361747, 0, 7584, 4, 6, 20, 0]
  - [76, 3.971536302918158, 0.043445145550678355, 0.3953624350908302, 0, 7679, 4, 6, 20, 0]
  - [77, 0.3299810173595666, 0.00579944634477395, 0.039167792243723215, 0, 7745, 3, 6, 20, 0]
  - [78, 2.9028597442787296, 0.04055433208091068, 0.30739397022826953, 0, 7820, 5, 6, 20, 0]
  - [79, 0.4697345950207611, 0.005046611600739913, 0.04676815739969179, 0, 7983, 5, 6, 20, 0]
  - [80, 2.200707171338618, 0.022552260949181693, 0.21894112578965724, 0, 8025, 5, 6, 20, 0]
  - [81, 0.002912389051588279, 6.39615799326251e-05, 0.00034903162154552704, 0, 8109, 4, 6, 20, 0]
  - [82, 2.243123347893515, 0.034327067683862754, 0.2492393120208887, 0, 8268, 5, 6, 20, 0]
  - [83, 0.04839502190705325, 0.000500529152831219, 0.004815200606892635, 0, 8362, 4, 6, 20, 0]
  - [84, 6.009939097340815, 0.061012007529096926, 0.5979085336226676, 0, 8450, 5, 6, 20, 0]
  - [85, 0.2732358666698711, 0.003960078398377448, 0.029618911734424838, 0, 8555, 3, 6, 20, 0]
  - [86, 2.732471700403809, 0.048763907707851856, 0.3240926350480497, 0, 8690, 5, 6, 20, 0]
  - [87, 1.930359443330537, 0.020595841771565492, 0.19211323403719, 0, 8795, 5, 6, 20, 0]
  - [88, 0.7869043724702091, 0.01839622449914022, 0.09632945392956442, 0, 8826, 5, 6, 20, 0]
  - [89, 1.832161897654575, 0.023809698824866502, 0.18522653261821662, 0, 8960, 3, 6, 20, 0]
  - [90, 1.485351496852886, 0.014864921379018054, 0.14778949502848246, 0, 9029, 5, 6, 20, 0]
  - [91, 0.018532383815460768, 0.0003136341683961125, 0.0020697390607159775, 0, 9130, 5, 6, 20, 0]
  - [92, 0.09743116626662827, 0.0010044774477703966, 0.009695864657614604, 0, 9238, 6, 6, 20, 0]
  - [93, 0.004563943117339378, 0.00010116879167598599, 0.0005345355331708578, 0, 9360, 5, 6, 20, 0]
  - [94, 0.139694741616675, 0.0017898903254626253, 0.014212492661989037, 0, 9440, 3, 6, 20, 0]
  - [95, 0.08357884680750964, 0.0008739835443261346, 0.008315754149043451, 0, 9508, 3, 6, 20, 0]
  - [96, 0.024709759407082938, 0.0004680673453492082, 0.0027421095285437465, 0, 9605, 3, 6, 20, 0]
  - [97, 0.32062153750293315, 0.006199532783179115, 0.039271356225404605, 0, 9789, 5, 6, 20, 0]
  - [98, 0.0014086939277597685, 2.5417025807305302e-05, 0.0001525787224837558, 0, 9862, 5, 6, 20, 0]
  - [99, 0.9500577264805976, 0.017178434694975906, 0.11328557678359805, 0, 9905, 3, 6, 20, 0]
# checksum fnv1a64 8f71c9f7379084d1
