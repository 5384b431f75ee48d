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

rng: 14892595317654770998 12903251850619953473 15583359133243249632 5167019814352701064 9368903645565997061 228449690792400232 6374686394719672884 5436221165183573578 9093917237182745863 4093753317820674694 9462883050813079226 2871686051488952794 5946428136161769690 8831008468454692350 2929513218418112492 15689353776147657446 3918343851663875675 9248244294705476308 7634291579475622463 13747758802913177119 16493563813891558565 2338262878898374936 4795040477672969145 862182537808225642 7627788636752845651 3111808792919411075 3870227170270795549 10137593213743131565 9803004469519829868 7449420678946905488 17051997610850534408 15987849327613422834 161012972043578698 9879725789220719232 10701800780215960542 1267599160493198250 843825834194816732 10272375944046876532 5549835944956409258 10469483990234003365 4289365029214475368 12967774413022329664 6577177836873275728 15795350281805850903 1271139745307654951 7909324854143543842 4241693776070386543 4967144732382834039 4254198779412854989 10316750110556159873 15974923787806463950 4517758194119199877 8769968617160149519 16006432849426777065 13761765296397877998 13121634173753796676 2621964868632040692 6639004530089556077 1896904072307235867 10643164930520626069 6122271436002305592 13080505135283490076 15076071915025314045 1368720707734658223 7851823276508813984 15278593642923578831 8461081684355166490 12580584452925477898 5157390468127184649 94914749780272333 10826038455873818063 11108930941247054798 4915810110264660068 1918746781344593700 8585108801446502932 12015213733700274414 16696734300244516764 1874925943287257357 8931826070394597986 1162630782113302963 16869327801289004378 17079771867321288272 12348424609745056097 6557021369076811659 16919129267460170353 5671784166719114794 15002192698107203542 8541686338957624510 11991490305008476911 17393109314223186062 11117709537044128614 1295063797354304770 17933052745342770569 6116202033252060817 18272804136110546433 7864371327772592640 5297199696445328459 12647320740420841792 11771567684863228282 11439432866230386498 3310972115949589323 3062436473204979108 17153242872264160770 15164532678986558033 7401593973369464081 17220111065917549632 6537913669433088169 4347740097378490215 17428305466273579260 2307086113535205860 2558746506033430974 17687828626358654615 4208930447299398727 1286732125120810762 8881143085569470385 14162969571456602908 149157064102050991 12429143440793612939 13658810854856517518 14246799634408914558 16665577276911333172 6033631920254026435 5817828216645307918 7733308335491794203 3535392723350722219 15606663426022583429 15577285554291058202 10010715198579313874 18196715318600383990 1932675289864223834 9642168663523137321 14960049548756480145 4045438996802041884 3231908867616405867 17892645090307061424 14881886870906883509 8685388368198893606 15068076064738070186 13512109590341589917 18069762544338497708 15103954841851675553 4166495384274347377 6515822243810547756 6761191207289415843 12254555470472753622 18223225554828441673 15450581045742545912 10499084449117276690 14879762792666017168 12759302689556223192 13067471490094356246 10242593626229889749 18057760541207663526 6449144294306709057 14307774607787879271 1722599870286495105 7177243199317713146 6438159875869551843 9725511334283780654 1400579902495053927 17175018951156853477 2842383557361285562 9286850125099078598 3452167691840564541 9590027517821760733 14847171803214890164 15655197721507793909 8222855199768064677 10412787465972493453 4427514407330319544 3779667612676462276 4364933637520113346 5988397975881816796 15120833360842047558 6994780795477709447 17695562326964555961 7467983618560646611 11300095946452048986 719492971505689249 826954378401582615 10351795550918988141 17434667723026910490 6027753543448317643 6923850204062960337 8775690114419103236 16315902115935592016 18113159689489146443 11071460163447891029 15357359402961027259 16560731624565404526 12364321596808627965 8695559756456480992 15684664684726226883 15035726111746795238 16984989172240539838 209391263406556433 8150655709904942081 16002421756179159357 16763591447717509767 13872109767379399193 16663193764637613563 2779901032232077542 2302586544102608032 12919100224445187105 15922727302358689011 2725849490213653533 8108333440172932664 7244015152413278177 14227512270552998959 701876782436343903 13998458676320485972 7528624368699110119 9484879977445270693 15491911881361934466 11348127461061266489 16962556648316212730 14835808925320211164 7949629565519725431 1855708951896460148 12386350654700911460 10087587520025186815 1975582210570787006 4556816890385925730 1807345170914057112 10404623774792497912 9697233303043764591 4736918687690891366 5878018523521056952 6300258990075135971 12372691695989898642 17002735676845091591 114765552464763217 5647673384308436000 6276779503453674789 13401901861663239980 14642363692127233031 10452144818381830103 3132540777595582053 3485585010289404695 2802398723619552497 16613850459930813336 8289964888676164866 8623134256734927202 17539878955519252344 2155613866070780589 2892500748311847653 9232893508366478016 17674312389522097946 5169917947922123976 17553284392353580919 3675094955552674786 17531652823454617527 15869320385457946715 564426218292251093 7557288297691714807 8960983017844946258 298609890411022955 9273416305898641824 4032313016362116258 15804653923468500210 11100727421903015821 11545029410900139892 4264709404328426268 7591472578830666519 4242879426717619832 7601410684860742329 14309525641401741762 6868480161715323671 11161879060662242245 13563012288476734715 10713861488134067050 14140255788593772117 17626364219791293674 8323173117658330792 7780193673524538402 4921568935137506806 301652990814266619 7926811885339407789 3278792480973965122 1795162177916328164 13032287138119010798 12337711888206314652 705311280798554826 5505469576698232836 14647822810055181301 3367731485460798524 8579248832929398313 8802240092444544207 8507155466497106232 17698704312197100782 9310882524016448978 8265272317832855687 14810570930790599167 10361416486993401925 9824714984532416516 159700104715414754 18299129663698105155 12900046500514913179 16306098619748534825 13331313852799361963 3896310533813082239 17081057616621265452 13345374555055554842 2115322100706718906 14767152960514242963 14429330654729510555 10823230257468571380 3855126940815404844 1070065728045556487 11787368582500571758 2719128966804493457 2044850664709150490 126
next_genome_id: 10000
next_species_id: 72
threshold: 6
innovations:
  next_node: 9
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19]]
  splits: []
genomes:
  - id: 9900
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3989757707045145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09690469402637425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7331597211238163, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8769217844805737, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.04753439798316017, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7871194372353769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5472576040666479, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.008607197493982977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10095738968985235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.788683963157002, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8260342175434285, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5138165123066329, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5762862422560344, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8912396925591506, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.11427038244584486, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8392786752217849, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.759290247466972, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2176128279820304, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3143512087551301, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06631404330315283, enabled: true}
  - id: 9901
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
      - {innovation: 0, source: 0, target: 5, weight: -0.054091893340280306, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6186263077100222, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6254610762962398, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7060350057885765, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5101567266468376, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2512937203682226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7829320947281388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4433902061688124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5878431284926553, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3210167607804706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3022764964214233, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8464856324794989, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.28169305931300026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8641303346261073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3083545358988238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5696319836764523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47155054638379745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3707145887693266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.46659124103423744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04032652765467515, enabled: true}
  - id: 9902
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6258779341462752, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.28637488326273797, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5683858693059836, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.997578890177327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6495743751722087, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1391898421106441, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15241472905568387, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1329679174110272, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5646213878551709, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6548463783497027, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.028725517808334544, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6831629039845502, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7020506651630847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.23680185581521274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41580606152457467, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.691538887467597, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.47041806602940084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5852317877298778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.41772417427177744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8376887238744855, enabled: true}
  - id: 9903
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
      - {innovation: 0, source: 0, target: 5, weight: -0.1646090263514468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4293441210116744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5159149972714099, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3038832206936182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.22989783297780897, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5144255631455001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6917954966242748, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3087938889018276, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4230919548967971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6382194459546888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1524254849072113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5244404665234521, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14892939152070062, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4154744763334315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8884077813443712, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.806697701176611, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6232991576148335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.811942853268248, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6500244272543256, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2589911089195025, enabled: true}
  - id: 9904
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9985830378248444, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.883248173070716, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8109174391789753, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5711776482791244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27340322608548484, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2710036835182208, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8994687111573121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4942323292603965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5271963105433184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.29140093149507096, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1704239619782586, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.889180887861923, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4075761897214554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8145854621606874, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2790921988796853, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35673047251044543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5561819288993843, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9946787837847566, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4300888400480296, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5230021001659004, enabled: true}
  - id: 9905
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3582559744128586, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2387287118206649, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17013422499655984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9379492640950442, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3533776693856927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3240838120078484, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5147988823114193, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.28694412972582906, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6420421996860224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14348064095771362, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11296595117826902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03282251771087452, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9158496295243423, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.05936996484511692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0025811037420035987, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7707974408112899, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5117114506530636, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9840624640431967, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.008979154336856476, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8755164118401144, enabled: true}
  - id: 9906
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8631529336656449, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.011756724083202164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.857676373972454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5360389909260279, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.0188280984599678, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.33962072997947934, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7101910021895015, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07939449359978368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.595528350601314, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.0051593068931001795, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9447414934364109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4378452608648, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7642247295502618, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6213802657815231, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5987389898655375, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1410791738711381, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5020949776745851, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13405286912854097, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7674540494358364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6198638038254476, enabled: true}
  - id: 9907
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
      - {innovation: 0, source: 0, target: 5, weight: 0.37948851345215795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6814373859509775, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8472558406626036, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3164274597833203, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.22394782474736985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7077548866646397, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49221820062917465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9728886560706727, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.07492349016596456, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07680319957799431, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5361898545268851, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.49169538109110467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.13041836074690405, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0890672102644483, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17013059053715862, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7020853317796572, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.257243154080969, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.26021151183138413, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.530627111546975, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6052156230741332, enabled: true}
  - id: 9908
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4385354329638318, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3213632061245244, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.12132464631979434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.182162568850728, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.30292442088394744, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.607576393667709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18581191889341464, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7005400582109622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26251428923139586, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.824495646373826, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6212118220705618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4764609264157327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.45794722585810343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.44823433964224013, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5437831901309342, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23610254138186404, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7708680005843775, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9645393336204073, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3413814535953483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30457626592689646, enabled: true}
  - id: 9909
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3942912981380009, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9162592179993534, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6578551007188003, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41613711860421265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02872976491697643, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5571729770992269, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1434245601876749, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5036235858014195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8797565641547971, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6673888290207464, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20418236068085793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9930851323819574, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9797606105546595, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9514678386183104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5465451044541125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1750228762630135, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16468358254172188, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3857833433403215, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4812793133327766, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4289433293422791, enabled: true}
  - id: 9910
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7221611968276356, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8857158171559107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9670663106834696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.023945853727857402, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5097886920871675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.48245753818780424, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22722306570393447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7301618342443235, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17947550780746235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15941849652862805, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24390023507457603, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5526863213803883, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48761334283860114, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13122485317090948, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6085482592570779, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7136981752544778, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.206626554203317, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7011062899987095, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8683194867534985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27880441345593976, enabled: true}
  - id: 9911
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
      - {innovation: 0, source: 0, target: 5, weight: 0.33535512334761197, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7256902049905107, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9701306093791557, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23840368353852615, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48086221149277364, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4334396813221919, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3293411421209007, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2817443330079217, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2495542777309725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9053180380622117, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8297104828218644, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.897029141295314, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6166617698449544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9842381827079028, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25763633730696145, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.804620293706372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3335328608518129, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3775355173929129, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9091674182721194, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.13998098540001136, enabled: true}
  - id: 9912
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4294095797523343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.781103955674298, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2926538894072317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.820542048227427, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9949591400127908, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6772690153721033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24033471920401372, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7246511866816685, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6496696896670888, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.12960265140694238, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6853197830607309, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12420904857473802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2586166879825389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6722177214828926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2276436632160792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7537565451868333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42894821106665115, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6367420135880186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9359227772515779, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7524155886097676, enabled: true}
  - id: 9913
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5612180841072989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36211387772352377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6950673920349979, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9620426117768153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8772333318191581, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46882659262288073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9395522496142936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.144320444079868, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.026550141179791487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5444376306315086, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9566271382125191, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7191877469473065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7013160381998562, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7623635833615052, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.349608350479619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05390068629346101, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28548555293968647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.363262357275665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7375052067795314, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.365007392532098, enabled: true}
  - id: 9914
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9956100989524794, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2518639392402535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.11964079426883178, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.670254293308463, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5735979379419194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8446240045868854, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9848873257501622, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4099959152807737, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.21806657145940767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6273683043796712, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19893461367422915, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4160069543169702, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.061181697451750505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6040045016798727, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.042380893310944634, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19129244336090312, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8197099290438454, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8029087594913018, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0335493303831762, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8456801892476928, enabled: true}
  - id: 9915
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4773679125015027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31242141144037894, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26311283352865034, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9960733842214717, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8097350879455705, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.24106323040639044, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6947846747323227, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7583105217147075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6081329558281472, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19910413694240692, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8211695785887607, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9485149933214163, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09282083862056045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5970503469719437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.042028091817987834, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7172409786962819, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6013625817196091, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2377200176370391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.719762885507834, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3830834735318087, enabled: true}
  - id: 9916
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
      - {innovation: 0, source: 0, target: 5, weight: -0.39233540172691317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.865018362398998, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6637451640780581, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.07744337359383358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6886566440872985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8459679070398123, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.24772428626601828, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.67498368704545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4184074547629564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.025391244867073892, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6156106278707152, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.15259272864988915, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9962503495877326, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8040493398480126, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.05981007778523617, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01060053853061338, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5680328701876192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38756281557425076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1762638543981061, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.48543678362640774, enabled: true}
  - id: 9917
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7050461745897185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9654539324601039, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9361224808817301, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.05056182985301283, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.10904240344953253, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4235637050267389, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6330776518600385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.254901546641777, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17295164708126953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.16953156606884745, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6877640636402871, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.18347453296290683, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7549522634783732, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8242940675966977, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4739281666223476, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4461193651309494, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.05439832317658366, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30479368842475174, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.829948516394696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8321074285590497, enabled: true}
  - id: 9918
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7900458751774182, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6552865051511647, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9160771980552038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9407589458585941, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4421187638859041, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11164287861279787, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6755225669238736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4564610362737467, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4082843495846338, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7901814754255834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9163915647834193, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.805957638559222, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2959179109144554, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22313009020760943, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4273713897503626, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13405149449839837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.06898529118693886, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8952054508277798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004630739846509524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.06328485274171158, enabled: true}
  - id: 9919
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3701827060156391, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3077474849442412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.43653273881969645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.04424380287403773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.46376466969520447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.030134299081319593, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9010703131036133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5658421451422837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34922087389471157, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3847804590793307, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3168395170087437, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8020745600413046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9024767224761558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9736573199460061, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7757908484056828, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.35377487141437225, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.42031866158236175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9445918859931794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.20880574957671327, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.048489345425148045, enabled: true}
  - id: 9920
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
      - {innovation: 0, source: 0, target: 5, weight: -0.91338851109494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.15704923558605555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7225794237205116, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43240486867873584, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31112245315993503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43067598275125984, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2901637814653759, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3638829066446194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8684208179751498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5918123082165063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.06506352684783012, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5093674609933458, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8322086643604563, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9593306627927094, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9178346544077838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4984942361303375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7418155309789731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7220283971822921, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09847755302948724, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33530015394991763, enabled: true}
  - id: 9921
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3072815442562862, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.43399788527454564, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.530415296496374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46888623754848524, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.025300555767294286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9858684911472939, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8271370596697578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5963169553942722, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9168939037912185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9778757588801317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6090254100994992, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8617592626967461, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8572135898021438, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3438752590380225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4019728463951553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.48470173467685784, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0178298008312745, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7818267067982769, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5236029819449741, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.016641346151238023, enabled: true}
  - id: 9922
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
      - {innovation: 0, source: 0, target: 5, weight: 0.004041899206258526, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12807339276496577, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9090283397488423, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7798554283184465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5544015276733876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.11637223930729235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6991864958812688, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17394641597091587, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9185139320893336, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33398289479917853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7279419737784667, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14958727200246336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11486921896568703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7622827982250233, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.33254157994415445, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7763318097473728, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5826725365196967, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7368886577332994, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.607854066328531, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3797527682679058, enabled: true}
  - id: 9923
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5784907259781567, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2912265211498961, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9287735655323537, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6681014050228462, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38362640609300724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7987028351571974, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3287463634394614, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7398560561649341, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4929606977849019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4157147067526312, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7248318374057954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3140142035110556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23646061824855935, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3925168423218499, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39830626983485495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.26721120327110004, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.49873536795946505, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.717243008409352, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5149888686839408, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14796391846885415, enabled: true}
  - id: 9924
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6078505379285719, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7139044203778655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7192787141812647, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.06844803873626515, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4654683803644539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4792947824912219, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7660574536158593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6627131930910923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6941019743641155, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8581888988324982, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8041000029384884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9344077691258301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23634857322609948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7585205694566253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.25802273710547774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2905420879237546, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7634406358038881, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.040677022941813856, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.156034678877782, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9132789741117311, enabled: true}
  - id: 9925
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
      - {innovation: 0, source: 0, target: 5, weight: 0.871645491989171, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.777329610827971, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8559182637048408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3709839410636129, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3746780382462458, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8388025341944987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7480552814190242, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7258274517152565, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8407967104196299, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9797684747899289, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11696613302922643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.028814174834325357, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3221635283357511, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8953388545303895, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6849860473909393, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6307384433524106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3101530858872483, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.007096795579988102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.705807179862795, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7923201610055444, enabled: true}
  - id: 9926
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3334895746654769, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.850023393982045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2629636509577833, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4495830544770816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5546141714001658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7187994402029032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.562271152065025, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5495308198434756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6009988566814448, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8834796831647698, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.014883559080059783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03934603416211191, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9382192657636936, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8095640279891652, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7065017981605846, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2739370924847935, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3506225693540195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.549622925444285, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7992836788820368, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21075752525808444, enabled: true}
  - id: 9927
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5035946411385066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.482260564246324, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886410575606504, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5705340185383727, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13738129254709475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8672617178144844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5730917665960058, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9806208853492775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6945758434986133, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35440308930464814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9028849376543799, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.0004785292720532741, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19595354910098872, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12044119646151308, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5415140856939591, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9741569876243354, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4831440321005145, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6051894055164453, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36104614631225274, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.37790029574936046, enabled: true}
  - id: 9928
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8377338483463459, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29829330818492417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6240879959189569, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2950012991050246, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5488721372926768, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5220095916362131, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.81180118477131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.06813476975521682, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8630622565087485, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5812028773029434, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21297179879919081, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.742589892413728, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.04223890125323759, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8258539387687016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2517054085902002, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.45622623220839764, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07686760695836892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7799835806256576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10170275989799116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7451182023643519, enabled: true}
  - id: 9929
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6379850312893312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4998077780978041, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.933065361054134, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36087989392608244, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4417675010009239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5536247994418122, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8574017341795657, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6422499350844078, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8969770203184613, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7561290072389955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.14015997767842636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6569366637502487, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5315772599385227, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.1398751872204822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9637559961855253, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9313327956582613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.48991584849827485, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6406492079038888, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4985718649948414, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9197773412887149, enabled: true}
  - id: 9930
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6067739116294795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2595690145072129, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18389800715288018, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32560256371846386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2176977771518891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7976067237089564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9470108543686806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7460753915596581, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.731604585350708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6011899843055948, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5997045547602984, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8928571099798437, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.23829225661827635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8097236022699696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.47200469216602725, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8142322350051259, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.036798366281211914, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9025337398601458, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.013602004463216577, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9606748042738269, enabled: true}
  - id: 9931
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6903983106847094, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9932364523485258, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.45473363748120565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.048917455811047006, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.778688587178455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.027165612137173722, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3658309809680689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3576622263573819, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.16709571078927854, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8558175073814942, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3728411156590439, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.02786174808863673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.22558916501532122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8212386509778606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.007294512783553531, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14367393790029737, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8409843013607368, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7139175871146732, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6460370480232887, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6442855675843042, enabled: true}
  - id: 9932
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7556403893234143, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.23921360388379354, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7482992571565923, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8779498598090523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4681110069501142, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.17215779343199333, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0257045105668936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6793687651544305, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2799387252369292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5117796292079395, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2549500606210311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7320522838302954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7876112609715675, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14253062225147928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2816262957656672, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0015385937575214115, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9537507727580621, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.345517599542462, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4117956882209042, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8852059995904178, enabled: true}
  - id: 9933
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
      - {innovation: 0, source: 0, target: 5, weight: 0.12457922393415055, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2962004734901116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2741328532134486, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3225113981015779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.644923130297206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7208251464696436, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.47675545679924203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7945842794276385, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2900052561731101, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6430331819735831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.21569962816159105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.40829021782289954, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9513477246019011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4413363380265001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6462070841867675, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4168290694726815, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.605050628767156, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25693417855838674, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16123053413103428, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.17351570845954156, enabled: true}
  - id: 9934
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8657725167426873, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4248701447280212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9355154403614159, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5867703482299513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6778306991069825, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5841366804197707, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.653695094855572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48451217710983974, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9666787998831501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6961098732679221, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20914890687468213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.556682014848392, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2995626570304766, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5758985986076006, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.43941311390154736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7127766922407672, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.039121924219708726, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6310898718235725, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.49645959759649094, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0023001707840033525, enabled: true}
  - id: 9935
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
      - {innovation: 0, source: 0, target: 5, weight: 0.07192512271298379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5347881859730816, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9943305477990829, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.14660977742896253, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.49790639339473164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5132471913946737, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7055205153659359, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4602016523107695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.729805848086144, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05211514547763696, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.38425373189990353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9254487759786427, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.44995487428316094, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7476017629116958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45448808798159845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9846867292514403, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6107112281135079, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8889700825403082, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24200087334251008, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2965539155579169, enabled: true}
  - id: 9936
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2788971521056063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.1716175664778956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5601384265028553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.36825102972912904, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.742034178666864, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1453646162538338, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5258169212522339, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8822234676045939, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6212176540744305, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7545238730210659, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7213835968862203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9905600280172511, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.20848213218743972, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6266924624275891, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5665880362947899, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45039998973383333, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.633924902766384, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06606753561107692, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.42585480462210534, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4870157649239184, enabled: true}
  - id: 9937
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5120873573460687, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9466599396688189, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2660486701340741, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.48253226928981774, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6856768018265236, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6698153375064841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15991007526632806, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6127436765121084, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6531015826310496, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5566752221909461, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7782518406569101, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5032917161966959, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2395083454233684, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8031556418722261, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44324437106609693, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.18471224307970457, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2522468058300207, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5126894166143878, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3726454108043582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7288469422288091, enabled: true}
  - id: 9938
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3202138980255642, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6163407688374587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22845596768404408, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22629695194140909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8188326404826765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09895514888049384, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15051617213813961, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.830072347790924, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39974824014519683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8174509528924314, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.782739267809194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.34273426448105715, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.020680780723734804, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5720642622802463, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02165254518668358, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5599857237639532, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5800678580054901, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.32672504996752316, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1467236901366007, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3340717314785411, enabled: true}
  - id: 9939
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7848976568672983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.0072047744462959695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9027281903474886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.532634221374233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8799309116668126, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46725038000627905, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2692699378553054, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7251355366218843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9875126188326866, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6924671289123498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5783774770849961, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7827582368090802, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9530866672790435, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.01336235455764867, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8812530582808238, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6427482597699159, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4111840603988286, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6606487278928312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9549308828128178, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11474147125215528, enabled: true}
  - id: 9940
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
      - {innovation: 0, source: 0, target: 5, weight: 0.412760426607083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.54807117787609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6574981028284086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17122514024362134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3439116104430877, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18687528307584955, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8963306342885526, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6062437806090226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05273994590729214, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.021655519207091967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7611420641141085, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7813299289779483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.894176716767773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.03476924726295905, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5867855115888732, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6665139191109248, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7943693824883771, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5077756811873957, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8605060891631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5498881325012377, enabled: true}
  - id: 9941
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
      - {innovation: 0, source: 0, target: 5, weight: 0.019172950229794594, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5410773384915248, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.01700780315790351, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9140661385067497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7232924031498389, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5863667230061556, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3905935858029774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.3234895489797107, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0492520439416102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4673829059158563, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.019361034588849968, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3093742673535056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.43569754844546216, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6631226865031383, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5909206234269542, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05568518218679097, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7311009868893821, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.019708948845024388, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5960970864154138, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7054277119639598, enabled: true}
  - id: 9942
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
      - {innovation: 0, source: 0, target: 5, weight: -0.2385208498263387, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4005052932784898, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39937715404522534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27192171256893527, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3814522390386115, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08505000014538111, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.06398068120448008, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2302654459186606, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8451955085908798, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.050847054031663674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6939102952039562, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3283575143494244, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2970095774945605, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4978644654092643, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6353401527938098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7398488261507554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.36948758477905175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8428103384415002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4809884172361649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3101964403181676, enabled: true}
  - id: 9943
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
      - {innovation: 0, source: 0, target: 5, weight: -0.40944420937789383, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9712197509980889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7684632729890828, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3999855142383164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.19863493912015096, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3527812651916875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.29615354959756335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3685749458938954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41548745751230287, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.904777504490172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8935455264378167, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.12110473940330468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8620750416489613, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2527344083214502, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.25102248716756126, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8516454403914779, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6622816910852665, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3803805937025533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8555016847193231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6851896496471341, enabled: true}
  - id: 9944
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
      - {innovation: 0, source: 0, target: 5, weight: -0.07756135849685175, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7043898692332915, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06839624121699894, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6334569572063729, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.12770223797372382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8188898863141973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7237704420031836, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9548227763007184, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.19190631021460924, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5438562232614326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5407280850400618, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27254193146861927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26546650234311375, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7595330491477654, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8869828706181198, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.914242692376301, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2119707422891448, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6777634185949968, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8583275131633687, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6998846343311407, enabled: true}
  - id: 9945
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
      - {innovation: 0, source: 0, target: 5, weight: 0.05520264849341472, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3549894364748962, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8308124883930728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1216980969469843, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09914790242828464, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.22126072272967034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9408258242718852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9049914591525694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6982873933449032, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3043680409312435, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9692010758968941, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.32433671033250255, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.02780154383687261, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4529452234307896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37488688897639655, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3953409614437704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.17363770226992892, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7333288358756795, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6004431550826879, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.22729154702685084, enabled: true}
  - id: 9946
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6621919085184629, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8931855322286486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9395865070311606, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7538835060280349, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24458564557139395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3074540129402692, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9345153480563491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07349015092305677, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.026491904648908715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.32702078248026933, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.22254491175802382, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8410461689796391, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9517709230245248, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04910924971584163, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.10937263678587295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.39028044368658343, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.065626736504234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.12404948763210677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7703998091703825, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.688555364950548, enabled: true}
  - id: 9947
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
      - {innovation: 0, source: 0, target: 5, weight: -0.33817972603545066, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7829920757699105, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4041654660868992, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5198914016948788, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9761622925353137, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6633209330084895, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.14916984943890577, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.48817968127890365, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.923792980989659, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2825311357135649, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.026061670693172223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5878225623852327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.29179950140247346, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.27736880344747017, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6961598074710973, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7090219010494168, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.38381030180433506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7988092664094737, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2465924303719702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.41322262724175585, enabled: true}
  - id: 9948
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
      - {innovation: 0, source: 0, target: 5, weight: -0.4396534917984676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7713871315336338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9522983523809514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9615212604245587, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7759606026800383, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9681826651407439, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13678836957131102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7877142981736318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.39667920712255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21740122604921197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.09924263460106753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.893813789856168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7152591166336482, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.583317536913067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8919461954263013, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.29242378210722864, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9181088466105831, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2140481880145897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9974877831239204, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5143378294517842, enabled: true}
  - id: 9949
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
      - {innovation: 0, source: 0, target: 5, weight: -0.529706406280078, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5570950767853662, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8563743734410718, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2009021397722055, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.30001490329156666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7437900534148691, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.005876703658301841, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.59141822355451, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2575642363146067, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.848524636577485, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.728133432509865, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9128316002924204, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32590752518526633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7831270222360769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4892852667684289, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5854118799366372, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.29122328004441456, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.13078882685658466, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5127649745473697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15046332261772455, enabled: true}
  - id: 9950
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8054653142083479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9382560309389729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0770603638335483, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.941026714646749, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35783605111866046, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5621919005329366, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3514572348527767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.826117012682072, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6728964768897969, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5759392280580025, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34339426143624197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6302240065203837, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.023932283672683186, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8298218138806972, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7123148858808985, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1505798141162591, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7771702591363747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.12110848363684923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9087118517767909, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6650156163157241, enabled: true}
  - id: 9951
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4922910473104165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.665553625590916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1406727304467279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.49803748973758855, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.028019842784373195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25385492037753665, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49059143605732136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22436038388411905, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07343682998208001, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5232934182751579, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9380029921468018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6912211745165979, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12181873634089668, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8717625844505998, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8312266039217475, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5338350953946567, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7168384097710359, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9444965633962701, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8725090955079464, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.36904630872054733, enabled: true}
  - id: 9952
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
      - {innovation: 0, source: 0, target: 5, weight: 0.6556501146851008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13136738813983917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15484936233857582, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8175364021934173, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6527407138013852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7362973315106343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6009527308037181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6874983819463756, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6005383228144572, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.007646727916972296, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6884422721709245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9416820413023927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37495780706193016, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.413303772004592, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.23054113811888954, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9610934090809937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.39138910045915987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4578142989804168, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6549986541094508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7413547306907247, enabled: true}
  - id: 9953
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
      - {innovation: 0, source: 0, target: 5, weight: -0.0583467318896258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6626326025270417, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18177120427156246, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.04677304294977369, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7035452373211493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8842070465412579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27303320702527567, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8992501553201426, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8836381783195539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7429391019826488, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.19058778353483974, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.855958554672559, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5994050581137167, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9914333474083734, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.700906008839703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1369378786721509, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.20004828822152865, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8099015085542343, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8589679277576086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14141198868489435, enabled: true}
  - id: 9954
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5063373444679802, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8069721274400166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6358521854199477, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17991646030084207, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2047645677617751, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5961257461165541, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.15791759168067165, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6311075656569254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.26633851589524227, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05441954306681707, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8227813704028839, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2653681486259065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5816528848855802, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.27428203928568395, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4749361271602488, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04967228783542965, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6978889773499177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.013777435071320232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6128570641572828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39768825611782277, enabled: true}
  - id: 9955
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3946800459938997, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8964910939756152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4896878820984145, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.454887088306005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8405487668541285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4698850718351375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5904331907596396, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.01756727895286425, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.606602526799755, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7911900555955544, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5334942347265981, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6497688957035461, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6246962238495555, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.11877214005760983, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6152131545113995, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6983708931604697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8190161763749562, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4337971827699043, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8457892751105904, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.44331732845887095, enabled: true}
  - id: 9956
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
      - {innovation: 0, source: 0, target: 5, weight: 0.9196443515136292, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5369470746522733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18307228841390177, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9416065314359412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26433984943113265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.17818257689844264, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8347760824508277, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3907850557271437, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.23218647651804747, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9368064370988542, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9473771563114115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5337892048603814, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8515562013682476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.28378089731019407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.06802598404817428, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.996068548353837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5032183468110609, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8402510905815728, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7118700057608545, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2461994351670247, enabled: true}
  - id: 9957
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
      - {innovation: 0, source: 0, target: 5, weight: -0.13622630549668724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7820871208518034, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23122561867428137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8660494852822005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8735259107097433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.763961012735114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9797985926289767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9499259453831383, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2981063323181963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4615419749701124, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3205582347135456, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.46588462429141364, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4263971786815419, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.1301313600823666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9323868493299403, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6773233680140132, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.46328279207790524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8707061398201312, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.22538034795518413, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.29609066651675486, enabled: true}
  - id: 9958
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
      - {innovation: 0, source: 0, target: 5, weight: -0.425790398636102, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.22059986259410902, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.011838230517087656, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10981977039145607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08251798068519722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7405866958488865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8973964071043377, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9349904559441042, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23808005036713098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5399094737436954, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9700594016524728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5391229981754808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.651597694965083, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.47496781410460565, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8014224360732396, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9302663469654868, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3590453230342989, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8509141048004236, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9639006284803273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9648260944555789, enabled: true}
  - id: 9959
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7334205936979381, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8041391058505063, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8060978036195132, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.06778373533752169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.25332982635452095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6589975281371578, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5886355771892127, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6088852074295612, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6820225732841034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11339352252518942, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.03863627894913724, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7848319074421553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07540989812368659, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17784356141989321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5124047705293262, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5051444354177452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13249936314274202, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7031065942830859, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1072229290900697, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7588552796305508, enabled: true}
  - id: 9960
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
      - {innovation: 0, source: 0, target: 5, weight: 0.05917702525613566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.0028486379308900744, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9924679744946276, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7407783278391882, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9037897727866979, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.887011430946876, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8643138710988956, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6557482571137718, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.797452611394736, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3612218872332007, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.21341709560023125, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08953938911592019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.27663485969880774, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.22585815646031215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6002190897998199, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7135895958643712, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2134257818328298, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6282915549145787, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.46707668007689285, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9917706759655724, enabled: true}
  - id: 9961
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
      - {innovation: 0, source: 0, target: 5, weight: -0.789451570461684, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2579225781651904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2827213152947501, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6910193605679327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5863711805739991, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7183737964380867, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.31623086387624766, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.11015067005976875, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07777370422502994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3318951588220356, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07611265281146418, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9790840979753277, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9508044109660618, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41349547644250717, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9339488304278452, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6077108572829544, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9552039199776254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4881233344667315, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2713489659446555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.607483864310737, enabled: true}
  - id: 9962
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
      - {innovation: 0, source: 0, target: 5, weight: -0.15964525860540202, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9211682919866251, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.80564440645519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.015105103311538581, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8017568088115816, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6905849769529497, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8420252687673135, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9521428245283745, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9662617561544373, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6225921285051172, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.700484937835417, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7156636895593964, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5450682799974431, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7346288208857776, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8949166084765607, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9800840713866523, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4657249641432155, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7846013873585704, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6565271707710172, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.08914904758323994, enabled: true}
  - id: 9963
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
      - {innovation: 0, source: 0, target: 5, weight: -0.33515244226201935, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.517545357262279, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8625330036648355, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9999094360699712, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7263245050357545, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5350522315125223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5442708536081047, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5280624362451691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2573169217454121, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8523383728811333, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3378750548869245, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8481457502082281, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2818005956099523, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.466482496742044, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2807689472291992, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23454646591007577, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5020244959490288, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6959235903615191, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.10157630240958393, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14657201361426808, enabled: true}
  - id: 9964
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7607836806831141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9890901017159821, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6695646639017832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9963739578871353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.17798956208067707, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8698487237439285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3356071184637601, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.16158646272493637, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05276161342276753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32168354277056577, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20089774075114786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5380028533522725, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.015909506432022047, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.012025741811442003, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.19018620683307552, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.43010366392823496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9052568006722761, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9316283317635614, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.1319946384830848, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.611110926730694, enabled: true}
  - id: 9965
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
      - {innovation: 0, source: 0, target: 5, weight: -0.764395392618195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.47849879334806467, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1190958681720562, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5648643524635768, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6932617467111655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.014321488395359072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4352457749313663, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8740071593012366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.20643997920144574, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20500720099321534, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.25590729018572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.28017016975878417, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7530308895305731, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5348065971039786, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23924732201987098, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5943333451487001, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.804709811289309, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.526191994571442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2927953090274644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3790866288200887, enabled: true}
  - id: 9966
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8861387314707849, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1572050004797081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8472518175708785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3269678189856371, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.42721158752492894, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7034559401873226, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.620067859058379, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9700951021533843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.008262220058656178, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18714076596548268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5772285243164113, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.681879621381958, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.937071485868509, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.20308066361385846, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.22526810782485818, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4090440008122347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5862091221992143, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18542017346002537, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.07787433847735614, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.31845276052262483, enabled: true}
  - id: 9967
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
      - {innovation: 0, source: 0, target: 5, weight: -0.026708072511166137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3595676561902288, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6316380607695122, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.45625212547784133, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.741914636829234, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9243528207407157, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6386771587806208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5414811142345828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4966310734418289, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9986366971564922, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6943508322392937, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7411284613588918, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8882599413872483, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5259561604294123, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.745528961198292, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4868605214985131, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6348904347544013, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20840439674040678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.30627594017307636, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7865319244569493, enabled: true}
  - id: 9968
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
      - {innovation: 0, source: 0, target: 5, weight: -0.17325097651292554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.40419508427209183, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14191797376448778, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6735309436249504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40357567090012747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4737305781451506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.40889395296043785, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.577628390974809, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.07358483841196439, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.15352466585171198, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.46556735794060256, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.242585782338673, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2979573327157754, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7295462666632873, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8801107379901933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.12587888694317906, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5650980718645393, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2021521157139221, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8709858779236297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9784701457185854, enabled: true}
  - id: 9969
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2135987522429761, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5830519819822628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.237682200690579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3015815118497436, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2114639787347834, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9322319173527946, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.817017978094593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10096714463185141, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6415398022068921, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5104540708830416, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7593029637220927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9143008664771088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6960609831780342, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2153343219311059, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.38665025947386167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4494120921269402, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5842701866367548, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19862545295349654, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.42994985053178914, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6762984785204784, enabled: true}
  - id: 9970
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
      - {innovation: 0, source: 0, target: 5, weight: -0.10013934834646321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5879623178537128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6603280484922986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32170571132279857, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26432164029772776, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6967935079610106, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8877543594841104, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9655262398822348, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6223060345046212, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.48011240194080185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.06330306932690699, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.1722798424011287, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.398709804609944, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6699405078058196, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5319608639145537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.10847148987680688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3156585557880556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1837508458057182, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.315758458323117, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.04333095891227101, enabled: true}
  - id: 9971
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
      - {innovation: 0, source: 0, target: 5, weight: -0.34433472052224756, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6817394096449376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8226365020997077, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3953692494822325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11403749191380164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.31264797838483926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3726266637593356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5028450060955039, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.05341357837184102, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7894870926284248, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8316566144033284, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33971317984120053, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6867419537191168, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8290291491095896, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5782810250284016, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9887782784129528, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4543256252073684, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8866841302980064, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.607306562944383, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36206992377993585, enabled: true}
  - id: 9972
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
      - {innovation: 0, source: 0, target: 5, weight: 0.5254216693599969, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2815227241746483, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5134233218963262, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.30659258002409473, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7111313417317962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9281005626931218, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4869020514725584, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.17887103840066199, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.28251489723389756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5010155566099814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2117619371406112, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5636251489711981, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18857000525095158, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.13486352924799716, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8816369409346758, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8328377561200662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9223887158084199, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6624641427806517, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7719274149057409, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20689428829804046, enabled: true}
  - id: 9973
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6441280648275343, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6208535997348843, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.649281023524295, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46201515163220175, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5742832354483443, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.08788287735325362, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8826845371195131, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6452732423160352, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.735234565811298, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6583044516117171, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.02876838458553599, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.712673940811521, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3240150008049092, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5742208357524969, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8389447083950017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10096429740932167, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.032358869500032084, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.06423346418312237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8382271355071513, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24224494356615622, enabled: true}
  - id: 9974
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5657444194729504, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4613452745941975, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8959464277358566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.016091642056124567, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5819865255170511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5674407104387063, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16147274577819704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8052167648610449, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6657844057146329, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9647348387474346, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5797816843732504, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37820243285903765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3907125178426536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6288645548087202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.21363672171347559, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3962289131814434, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37759123612907364, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31923446275185063, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.035564308432522784, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.695004839794239, enabled: true}
  - id: 9975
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2243429963542123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.015898693102885053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7921073183917544, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1067413445769585, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48457971574683123, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5568181583779976, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.16966862951947825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2781921335739155, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1631576395032701, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7025028002896143, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35058260759754156, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3903150100482482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.32433014099187263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8673736588246279, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9442702473559674, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06731224026669524, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.30056049308908217, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49881321624416053, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1574345300660529, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4899677316095956, enabled: true}
  - id: 9976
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
      - {innovation: 0, source: 0, target: 5, weight: 0.8225117362496133, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9919868606576356, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9478314855793928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5639569506952804, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7295636273399335, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.0966745729849865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5833303952549329, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7823272460223156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3304838152968197, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9959843978045688, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28346167456318927, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5404242728801496, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26497734792160843, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.053931149749835816, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0795935385567994, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8463857229502021, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07381165597004702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4576431009755857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.08246604339799202, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06368099379918157, enabled: true}
  - id: 9977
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
      - {innovation: 0, source: 0, target: 5, weight: -0.955066188558156, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7071009442751679, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.01127773243790231, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17635499252831077, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18700249969350868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5260225000281002, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2890394983621798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8622890000283043, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9526910480040525, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5418348819870034, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2071831214395552, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3793788318614646, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2954288835395025, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5631869453447518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2349815276414564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14277311014694694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8658802722217667, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6704798643499208, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.22095161724545598, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6441695732224841, enabled: true}
  - id: 9978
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4847042124465675, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06046801290399695, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.265223731013454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.31460909927018554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9239309856788882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5192993853268477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37446399426666366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02191800453386117, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.032756859408247685, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25038965778410627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5229817704743966, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4812494244157879, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.034133613557665976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.08560721548152173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.018598774570656174, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7806894226372529, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2009930816552601, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6472190273436069, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8826305339882063, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19361446210457545, enabled: true}
  - id: 9979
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2628897811474349, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3694361072584451, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5041404499408928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6966522970895761, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48814364688943, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07445786533711685, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.26097862810522465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12156237715381213, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.839552180449131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5007382536680571, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04443715482388533, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10235881795758162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.19578901581469044, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.11333470274636004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.09235917673293792, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7551431388808707, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.43276847823337095, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7111071746205364, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8606297870906949, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7395639210789935, enabled: true}
  - id: 9980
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
      - {innovation: 0, source: 0, target: 5, weight: 0.4179942040987088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04072756848533654, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8344571176745152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4284341279062718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.24969936088630829, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.889575583020898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09904947471722103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.48633186502025194, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7451959495239433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8298801034876266, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.9551723250122495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2776107143043205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9979849904674059, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8372769194575136, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7688628281397587, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.33125698761179145, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.02406414597060369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9651809991577187, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7076709806723702, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.19619296665669594, enabled: true}
  - id: 9981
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
      - {innovation: 0, source: 0, target: 5, weight: 0.2758408088584239, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6199515032102527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39052803698919725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7776811097278196, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5647076046737571, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38486067809789004, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.950073415409914, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7344109105186263, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2833271537166342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9838237940936132, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5024067707441975, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7643915420605549, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5362299305568456, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7926441112018665, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.41565033363578774, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9506832516527106, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9533939764840924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.944636855292015, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7208334601215083, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3037538125628496, enabled: true}
  - id: 9982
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5033004927086799, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6437787633148688, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.29411463908513613, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5447527369914664, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16251833708912122, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.14557774689653202, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7627836912393031, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.08194731516042841, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8817800251711132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8961449572633855, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.20108038503470738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38271939419116485, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.15808100715228535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6215583799741546, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9530956885704855, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.131421010125657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9041579527624353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8604680924556194, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9854887892352051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.09064313093186982, enabled: true}
  - id: 9983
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
      - {innovation: 0, source: 0, target: 5, weight: -0.5440987164275652, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.25772092834394233, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5699920370366867, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.08668408568674746, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.304208749984918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3540777198639147, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.0637351000363513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.98760559132679, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3211106377389057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07399769475261486, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9765615317318765, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3161650676228007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47432228918428443, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.826025450465609, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6339009552317085, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.562164261436517, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8226999222373081, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7351084909515075, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.27841780025957585, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7675904665603617, enabled: true}
  - id: 9984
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
      - {innovation: 0, source: 0, target: 5, weight: 0.16377880255463473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6994091049433002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9172361071516852, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.0513188431654672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9404089130002573, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.039203900695066185, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8857743928858868, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.07558016604038453, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7704815187297813, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1229433887046465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7364276627120265, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.22371547565403627, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9753321515398301, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0748571752630447, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3023554198568097, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7598346922780153, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9880482069408556, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31660417774577887, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.29489266749750676, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3606850304131499, enabled: true}
  - id: 9985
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
      - {innovation: 0, source: 0, target: 5, weight: 0.3855013668630092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9848177279963986, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7887289946231917, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.555835456536319, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8251164252337799, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7576519586492432, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.34629223466290515, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8610077825480726, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26631737333462846, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3000504213134607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.010295147982657848, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.36523783098138396, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13346156972329948, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5949691765292591, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.37109794153655784, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4261550378160128, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.40972450658098736, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7534592360124865, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.04300478920458639, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8179962200383069, enabled: true}
  - id: 9986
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
      - {innovation: 0, source: 0, target: 5, weight: -0.13937864250540088, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9422909486162199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4682892041889368, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3553062354377621, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9492639077546206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3025410263398378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5696501465137898, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5492581931874887, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.948483036950323, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.20644338606889923, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.34539690385482436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8490754570580226, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3185627746141826, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7377071480899877, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9713556298285391, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3778129232140053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9592991143856011, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5856738906736789, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28801672111412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.36221229858427684, enabled: true}
  - id: 9987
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7076701228775546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6389101478883761, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6333719177026724, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.44393162916329554, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.029498309101959608, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9717641348922963, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.471149358405198, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.921396955679086, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.11859289414786733, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.43413066841040093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.768446208549614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5899294102397667, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.12167358335333, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.612197861004784, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.280030614511243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17295172301580997, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4246893071963789, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8364392281843089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2280361467039056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.49096873116203565, enabled: true}
  - id: 9988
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
      - {innovation: 0, source: 0, target: 5, weight: -0.47836524328130836, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.768653433201399, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08397225993939039, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8430965074658867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19646684890210953, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6546945151134842, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41331577692853827, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.07591404783487699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0065926868689087925, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11916270645605853, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4692651329602944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37699962252810026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1005179407447272, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7470733527512887, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16061278884568697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.590604221570928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2770930314315465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.41469012345354184, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3964627119380342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5168334537691506, enabled: true}
  - id: 9989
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
      - {innovation: 0, source: 0, target: 5, weight: -0.6123682472049525, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.17433444824498445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06595849264437237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27577572507179227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6083018474222632, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4087931810289678, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.18174519985230653, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3309970344425519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8480384227738715, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5237987588884261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5171094620204566, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9574688296496912, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6914659081857184, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.046696688092745076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7168323345065604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8363970188339496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6507214964349748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.087330426912539, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.020603898703152934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9900489814212605, enabled: true}
  - id: 9990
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
      - {innovation: 0, source: 0, target: 5, weight: 0.18816729661671938, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.20674072971486868, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2874283262954207, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.39391031681360666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5855902634015051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7353519061610214, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3067651767195665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7967381944552654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31357139660203615, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38989796445641445, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8233320123767169, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5789159150036585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1418364161039558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29263632775606707, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6477377054911697, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.32760001069873645, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9998700800958875, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.526564226363311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.48697540213365675, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5110591610797555, enabled: true}
  - id: 9991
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
      - {innovation: 0, source: 0, target: 5, weight: 0.07468517848285705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5046054675693747, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8621420704374907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1777781254918831, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.010562057072623032, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.47150175375261427, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5421578966673519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.20867924776780944, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.256780992495828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9327168432226549, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.22642569437739635, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9273123798524827, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7378186007435428, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8287052751505544, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.46285638104763405, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.3158845737021314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4819741242277724, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8655093038777391, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5642252754394141, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3521320957576062, enabled: true}
  - id: 9992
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
      - {innovation: 0, source: 0, target: 5, weight: 0.7473737002361911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2038967438531587, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.03806943536952523, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5014016525517027, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7756536087715049, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6028110780613696, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4575260371626173, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1870916570925123, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.44988647923047176, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6693760967784392, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7316666906954821, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.31120009983613905, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7032052943309091, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7085781283481221, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1426830753241739, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44917555906082307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9119133172402303, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.33767929406586794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.25792143922462096, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.05087131285257107, enabled: true}
  - id: 9993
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
      - {innovation: 0, source: 0, target: 5, weight: -0.3965953188147091, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8332808088080579, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8699961944205596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19004089039703942, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4823500893383146, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8842861894001406, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.733163243507875, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.01693622878257206, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8596916245934678, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.18825921076726582, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6605784811491207, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.01315655155395512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09736636747996452, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.834902851622582, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.762503919459192, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06331209964116691, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3517416286360826, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04101197385993749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4842944170987231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5060902430759946, enabled: true}
  - id: 9994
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
      - {innovation: 0, source: 0, target: 5, weight: -0.977972725395625, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.2160168610242983, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21884955235942316, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1204074124070702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3254827621513847, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6532923222071538, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9286713737625305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7534368380516443, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5604342671589291, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7233250604910848, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5841732130499304, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14448557913388016, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6885880777191686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9889601454665027, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7159295183364212, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3005416750250409, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07417277164495517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.46224924942672296, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6739381057759726, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3410969077792636, enabled: true}
  - id: 9995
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
      - {innovation: 0, source: 0, target: 5, weight: -0.31947239821118334, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.36449444574140966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5427143666545857, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7225507134392739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1631285614232112, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5861048117826586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5431277511277237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6564488414279281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3032114011655187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.143307834213231, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07531835548585075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7510731489061184, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7251077852140038, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3346237490318753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.49883540096227397, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.13508459142834472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.030457219905436927, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.044996373925938915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7395941092202143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.07496106530263891, enabled: true}
  - id: 9996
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
      - {innovation: 0, source: 0, target: 5, weight: 0.012928085343001827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9048853884030397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9027025749175861, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3514245691895004, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5646396581424984, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8699837896498104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5400754287346818, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.22279646940951237, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5105570968187898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7636207722070605, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47041796944669545, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.491908914735389, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.47706648608732327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7740883134832157, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9257293704278244, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6915656588820995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8178520442981427, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04352731937457088, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8084590854834457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.656388091788515, enabled: true}
  - id: 9997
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
      - {innovation: 0, source: 0, target: 5, weight: -0.47723297077823923, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03823637385765033, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.829512902950674, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7282852672567293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5069759467244661, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28232800652642176, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.43330194678143674, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.446729672139192, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2705501958419605, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2681840093432899, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3728144692946507, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3377624230879983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7866040601330841, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6573616984134341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.758828581345701, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.061536094402967034, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9541010270905408, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8619379193922243, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.707308877731716, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8058291534995159, enabled: true}
  - id: 9998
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
      - {innovation: 0, source: 0, target: 5, weight: -0.8629577227850915, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6299454555698201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5426384052998143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20058988761819485, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.807774711273241, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1619507051318969, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3371796045856943, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5530332233505977, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8342439338650249, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0017388351972500438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2662114875617734, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2529564486289111, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7830366077255815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.25717743769909407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5230903851602537, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07281750273550025, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07014267854045242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.01836288006031883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3593666855422484, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5580349704332181, enabled: true}
  - id: 9999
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7925248799598461, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.14733103607712583, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9561751618010843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9397343329349517, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7329439361587007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36406830183946925, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.765260749424701, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.25881214168945954, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47669111670874953, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5833906932266391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4977318615086186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.1736690548390032, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3166785803989338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4727738595252371, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.675315417487933, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8989490129642543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.1157065662119654, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.13335498562488968, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.19328572194341231, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4131617036168196, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 0
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9910, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9935, 9937, 9938, 9940, 9941, 9942, 9944, 9945, 9946, 9947, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9961, 9962, 9963, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9995, 9996, 9997, 9998]
    representative:
      id: 9812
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
        - {innovation: 0, source: 0, target: 5, weight: 0.9151293399656275, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8892232160518587, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6521542607509738, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5163616857884985, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.5565479645105693, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.268724616951282, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.8417144820111324, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.30905666232601514, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.28594538727545293, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.048452479646075686, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.050625476094787514, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4449213491649062, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6178258255066238, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.16151765599218426, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6832291265930359, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.32012214658822025, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.43586403050519595, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.7309374254658543, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.09576556199019337, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.41435096444807384, enabled: true}
  - id: 1
    best_fitness: 5.375054784696004
    last_improved: 98
    created: 0
    members: [9911, 9912, 9920, 9934, 9936, 9939, 9943, 9949, 9960, 9964, 9982, 9993, 9994, 9999]
    representative:
      id: 9802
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
        - {innovation: 0, source: 0, target: 5, weight: -0.7896182888657233, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6263050903020309, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.994953278261524, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4380535381276378, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.16219046291300332, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.952475016910489, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9743950424916688, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.1637543860517221, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4063436108026264, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.020191107563003907, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3494212518183386, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.05152619565207606, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7046331740901239, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.0510854114174224, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.1394908732406599, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5437179157152967, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.23157140895747919, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6828559530049851, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8093724179771582, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3217368580249118, enabled: true}
  - id: 68
    best_fitness: 0.00600744398602447
    last_improved: 95
    created: 94
    members: [9909]
    representative:
      id: 9889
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
        - {innovation: 0, source: 0, target: 5, weight: -0.19902853834578238, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.544586207513214, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.14262234531964824, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8780298932059152, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9452201179940294, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.08464888746889798, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.3396922530241917, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7087403568902864, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.32558884318687875, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.43539192279043637, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4792762049815342, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.6831328534852996, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.010324451326146677, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.9165111982476626, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8142209234445614, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5495644808483726, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5918069320386206, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9458984244795621, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.6882091033783051, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.39507531670263685, enabled: true}
  - id: 71
    best_fitness: 2.8297594012665715e-177
    last_improved: 97
    created: 96
    members: [9948]
    representative:
      id: 9833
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
        - {innovation: 0, source: 0, target: 5, weight: 0.854260569242528, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.960639908838385, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6245198875559839, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.7441772449863977, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.26162446733479494, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.08452302235847853, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.40211464144014486, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.23510269954728513, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.2201391101983572, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.22006364899988418, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.0016243261567514544, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.9479537848289128, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8544401885294706, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.2384407251915619, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8235039952443457, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.27946148647597213, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5195410610233091, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.3988839739967591, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.28875008133698965, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7524652715781022, enabled: true}
champion:
  fitness: 10
  generation: 0
  genome:
    id: 77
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
      - {innovation: 0, source: 0, target: 5, weight: 0.14808306230341328, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5116859216838241, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9783522321817062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5815478190181853, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.02618955866465167, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2283955062681522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26948731293024175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167525591906513, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9491187232658536, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5526945653565665, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0033079737814767363, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9163317872871195, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16529714022441633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6945543932296137, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5879589140078865, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09617556526573745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6944833968777868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9149479684112634, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8786478928703769, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6749136867614325, enabled: true}
history:
  - [0, 10, 0.10050888116446305, 0.9949479510276236, 0, 77, 4, 6, 20, 0]
  - [1, 3.7531109885136473, 0.03753124610706491, 0.37342981467381986, 0, 172, 6, 6, 20, 0]
  - [2, 0.36901760170222564, 0.006087830345348246, 0.04341263347663076, 0, 231, 5, 6, 20, 0]
  - [3, 2.5024157357421384, 0.027841413857085825, 0.24947403866805076, 0, 329, 5, 6, 20, 0]
  - [4, 0.4957040124454251, 0.005427793747139804, 0.04947561140063824, 0, 407, 5, 6, 20, 0]
  - [5, 1.789683939818985, 0.02615525520204114, 0.19174599551387492, 0, 568, 4, 6, 20, 0]
  - [6, 0.8709192605842848, 0.00909469263258309, 0.0866746497071664, 0, 699, 5, 6, 20, 0]
  - [7, 0.14646949876497617, 0.0016179678979903892, 0.014605837901943489, 0, 712, 4, 6, 20, 0]
  - [8, 0.3943658956390412, 0.004058428416721549, 0.03924344358848883, 0, 862, 3, 6, 20, 0]
  - [9, 0.24174835838243122, 0.0026491513755688106, 0.024104788702100866, 0, 908, 3, 6, 20, 0]
  - [10, 2.8514416932203073, 0.02948878899353772, 0.2836672042199151, 0, 1010, 4, 6, 20, 0]
  - [11, 1.2775983947290604e-05, 1.2817558508312959e-07, 1.2711567795230672e-06, 0, 1124, 4, 6, 20, 0]
  - [12, 0.026056543464141928, 0.0002741848476172944, 0.0025929590720547195, 0, 1285, 6, 6, 20, 0]
  - [13, 0.8067340687283853, 0.008745875065422529, 0.08037753130738917, 0, 1359, 4, 6, 20, 0]
  - [14, 0.19116579054693927, 0.0019429676163712146, 0.019019618447617653, 0, 1436, 5, 6, 20, 0]
  - [15, 0.18031318412390807, 0.0022431834947499014, 0.018373114229206244, 0, 1562, 3, 6, 20, 0]
  - [16, 1.7428296068481686, 0.018377551335721342, 0.17341419217425225, 0, 1671, 4, 6, 20, 0]
  - [17, 0.03986285840975472, 0.0004319597027540641, 0.003967623507756815, 0, 1719, 3, 6, 20, 0]
  - [18, 2.4432119412436633, 0.03346815427900744, 0.25673450461519576, 0, 1850, 4, 6, 20, 0]
  - [19, 2.7793701256407166, 0.04924377889000116, 0.34595157450324515, 0, 1936, 3, 6, 20, 0]
  - [20, 1.2490754327189613, 0.01251765399704514, 0.12427893913200763, 0, 2031, 5, 6, 20, 0]
  - [21, 0.09434166062109582, 0.001134970312743981, 0.009547368946623638, 0, 2146, 6, 6, 20, 0]
  - [22, 0.3488890630516687, 0.005747031437837096, 0.037111982893608425, 0, 2264, 4, 6, 20, 0]
  - [23, 4.004507091591639, 0.06981153836559283, 0.4612655303303824, 0, 2316, 6, 6, 20, 0]
  - [24, 0.6292263206336141, 0.010887712913817613, 0.07654793130117389, 0, 2426, 5, 6, 20, 0]
  - [25, 2.910073707125732, 0.029330018713646697, 0.28953172142820194, 0, 2501, 5, 6, 20, 0]
  - [26, 0.397465090059748, 0.004125656287789203, 0.03954738304394559, 0, 2638, 4, 6, 20, 0]
  - [27, 0.045481741230336076, 0.00046588945176867286, 0.004524919750725236, 0, 2769, 4, 6, 20, 0]
  - [28, 0.5410071875811675, 0.005597808572287447, 0.05382372758871645, 0, 2818, 4, 6, 20, 0]
  - [29, 0.1787459754732235, 0.0024507246565132032, 0.018252159325610067, 0, 2978, 5, 6, 20, 0]
  - [30, 0.42848980683585236, 0.009483790460324156, 0.05486346233461446, 0, 3021, 5, 6, 20, 0]
  - [31, 0.2366195373834247, 0.0039699732548383725, 0.02722925232261857, 0, 3195, 4, 6, 20, 0]
  - [32, 0.0026777287201609676, 9.280119302741857e-05, 0.0003952709197622467, 0, 3232, 5, 6, 20, 0]
  - [33, 3.3803797713843773, 0.033967097621656166, 0.3363289324474645, 0, 3380, 3, 6, 20, 0]
  - [34, 1.760093946284902, 0.02774442416771055, 0.1880698719781749, 0, 3445, 4, 6, 20, 0]
  - [35, 0.05429172648355527, 0.0010543541547398195, 0.006845143722593014, 0, 3577, 5, 6, 20, 0]
  - [36, 0.1899002555191868, 0.001926366237658264, 0.018893524066529194, 0, 3608, 6, 6, 20, 0]
  - [37, 0.7758030064628764, 0.007797704252889861, 0.07718834617562985, 0, 3705, 3, 6, 20, 0]
  - [38, 0.0006071957818527306, 1.5489475430197456e-05, 7.984656396077994e-05, 0, 3899, 5, 6, 20, 0]
  - [39, 0.0021099555957281367, 3.9466334045457146e-05, 0.00027126208928749735, 0, 3984, 4, 6, 20, 0]
  - [40, 0.5736938317570607, 0.00731993109804762, 0.05847382527125696, 0, 4024, 4, 6, 20, 0]
  - [41, 0.26867619461149517, 0.002845780347987833, 0.02674215588472986, 0, 4101, 4, 6, 20, 0]
  - [42, 0.23667099212196346, 0.005218291331725617, 0.030618197316625802, 0, 4296, 4, 6, 20, 0]
  - [43, 1.9481739250192256, 0.031495486164556274, 0.21295058057523947, 0, 4370, 5, 6, 20, 0]
  - [44, 1.7349566477009337, 0.026050958670532417, 0.18302726823781948, 0, 4410, 5, 6, 20, 0]
  - [45, 4.731538214136887, 0.04756844711849069, 0.4707590422886881, 0, 4528, 4, 6, 20, 0]
  - [46, 0.04699903241767138, 0.0004785245538275491, 0.004676130239209823, 0, 4631, 4, 6, 20, 0]
  - [47, 2.2139711040122605, 0.022808526441857695, 0.2202662672674984, 0, 4796, 5, 6, 20, 0]
  - [48, 0.046999031405676274, 0.0005693425112019451, 0.004713626939939544, 0, 4820, 3, 6, 20, 0]
  - [49, 1.1458838212746867, 0.013499665285350505, 0.11512159961511374, 0, 4914, 3, 6, 20, 0]
  - [50, 0.5688209341697871, 0.005957770769613175, 0.056630756345064016, 0, 5030, 4, 6, 20, 0]
  - [51, 0.018532292449413915, 0.0002819500532569554, 0.0020704256190548624, 0, 5111, 5, 6, 20, 0]
  - [52, 2.600872074895422, 0.04575037388958513, 0.3003411607098512, 0, 5204, 2, 6, 20, 0]
  - [53, 1.6384413194464424, 0.025952010753333834, 0.18349677139642387, 0, 5303, 4, 6, 20, 0]
  - [54, 1.9321342387845124, 0.0377057478278799, 0.23446462053259157, 0, 5441, 5, 6, 20, 0]
  - [55, 1.0201958987232247, 0.012702820955650285, 0.10415609505417277, 0, 5543, 6, 6, 20, 0]
  - [56, 5.290279805288776, 0.05525335320986209, 0.5265709731070993, 0, 5693, 5, 6, 20, 0]
  - [57, 0.27145863207883225, 0.003324028424205745, 0.027434715452747838, 0, 5778, 5, 6, 20, 0]
  - [58, 3.381194735493287, 0.044379983749729686, 0.34990290980970895, 0, 5887, 4, 6, 20, 0]
  - [59, 1.2799165854823256, 0.02859162679740963, 0.16736504939680338, 0, 5956, 3, 6, 20, 0]
  - [60, 1.0016186108579657, 0.011348648590299538, 0.10020716832213034, 0, 6013, 4, 6, 20, 0]
  - [61, 6.098992199817014, 0.061160428734672354, 0.6068258796265089, 0, 6143, 4, 6, 20, 0]
  - [62, 4.9918387791602115, 0.11193410837955171, 0.6776697982308444, 0, 6293, 5, 6, 20, 0]
  - [63, 0.9660704787831784, 0.01972037175948642, 0.11475456100522638, 0, 6303, 4, 6, 20, 0]
  - [64, 7.081158270943442, 0.08926692417851276, 0.7127155044413371, 0, 6432, 3, 6, 20, 0]
  - [65, 5.733084442097857, 0.05741420954783804, 0.570426882919446, 0, 6531, 5, 6, 20, 0]
  - [66, 0.8738254698186438, 0.020951814916919616, 0.12263589742121553, 0, 6635, 4, 6, 20, 0]
  - [67, 0.18842729443284842, 0.00207175648122485, 0.018796384463800775, 0, 6711, 4, 6, 20, 0]
  - [68, 0.7410813212701596, 0.012305971756137115, 0.08794266173589776, 0, 6883, 4, 6, 20, 0]
  - [69, 2.3079374849095906, 0.023633578995475225, 0.22964738683437264, 0, 6989, 5, 6, 20, 0]
  - [70, 0.2783646876615447, 0.002796422992917546, 0.027695793824640106, 0, 7088, 3, 6, 20, 0]
  - [71, 1.3004297815588362, 0.01661512144994208, 0.13227798697260232, 0, 7178, 4, 6, 20, 0]
  - [72, 1.016157737823111, 0.022101726151369485, 0.13529568067503275, 0, 7286, 5, 6, 20, 0]
  - [73, 0.46705298869501277, 0.005876494212076455, 0.04759145971486073, 0, 7348, 4, 6, 20, 0]
  - [74, 0.31558380404956565, 0.00336014343878919, 0.03141173477880017, 0, 7489, 5, 6, 20, 0]
  - [75, 0.9660814928045223, 0.013126818367147585, 0.10168121643187067, 0, 7548, 6, 6, 20, 0]
  - [76, 10, 0.10001929690781097, 0.9949855077698992, 0, 7699, 6, 6, 20, 0]
  - [77, 0.22849785677776305, 0.002413877857647614, 0.022735556072976452, 0, 7782, 5, 6, 20, 0]
  - [78, 0.6163253562345216, 0.006218808258954334, 0.06131934130619603, 0, 7840, 5, 6, 20, 0]
  - [79, 0.003762127118144984, 5.102693007825692e-05, 0.00038885517912577597, 0, 7952, 3, 6, 20, 0]
  - [80, 4.457469747777178, 0.05062725665899062, 0.44686783789343365, 0, 8056, 5, 6, 20, 0]
  - [81, 0.469903688666817, 0.006817155075318516, 0.04914715099424908, 0, 8171, 6, 6, 20, 0]
  - [82, 1.0507416765673545, 0.018344579883479827, 0.11946698321449724, 0, 8201, 3, 6, 20, 0]
  - [83, 0.043443305740646664, 0.0005705021480788987, 0.004482031531932801, 0, 8307, 4, 6, 20, 0]
  - [84, 0.05805427806844397, 0.0006557440439406555, 0.00579149042990981, 0, 8431, 5, 6, 20, 0]
  - [85, 4.186828963925469, 0.04879482410600345, 0.42022282965203317, 0, 8522, 6, 6, 20, 0]
  - [86, 1.8249551065757128, 0.019719298576137568, 0.18201729275792622, 0, 8660, 3, 6, 20, 0]
  - [87, 0.022293363583521707, 0.00022393115258096893, 0.00221807250425652, 0, 8728, 5, 6, 20, 0]
  - [88, 1.8392712861444793, 0.01968731496856512, 0.18331016507492126, 0, 8839, 6, 6, 20, 0]
  - [89, 1.8278407435403297, 0.02708365552541508, 0.19607837758429086, 0, 8983, 3, 6, 20, 0]
  - [90, 0.21439304731676678, 0.0021984279415091955, 0.021328426738730748, 0, 9086, 4, 6, 20, 0]
  - [91, 0.21438443205456031, 0.0025194116926085656, 0.021585772183374378, 0, 9160, 5, 6, 20, 0]
  - [92, 0.42891158778229677, 0.0044583760156045055, 0.04268769807444004, 0, 9241, 4, 6, 20, 0]
  - [93, 0.8561634399681399, 0.011529501146245342, 0.0889333298723456, 0, 9393, 2, 6, 20, 0]
  - [94, 0.5845030443488289, 0.009442711118348782, 0.06741916858780105, 0, 9467, 4, 6, 20, 0]
  - [95, 0.21396413027288097, 0.0022164664509613354, 0.021290316186656267, 0, 9547, 5, 6, 20, 0]
  - [96, 0.9660671193922562, 0.01098915338343932, 0.09643608177478752, 0, 9637, 4, 6, 20, 0]
  - [97, 0.0009282670490832095, 1.1772723872411812e-05, 9.380284470600223e-05, 0, 9736, 4, 6, 20, 0]
  - [98, 5.375054784696004, 0.07389838208427904, 0.5522758357538049, 0, 9876, 4, 6, 20, 0]
# checksum fnv1a64 57aaa26501e26020
