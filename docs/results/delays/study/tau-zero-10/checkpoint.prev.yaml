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

rng: 16257765850536252696 7485078200387754939 7188813238379259176 12431219731550603811 13543272113316811938 3625506541133843728 12359469649061285239 15251883901008274229 1233037915914452286 11141278136064399278 18242692577379693810 5944095437810137224 2011626990269768754 7244943124091604254 269264686969814803 8478478354849158350 15017847470121829641 2320034843429098682 18254521698574616377 10830031160135962029 13276367071428281409 12154606900054930872 2568911694438973265 11444548184315890791 1020034808101307952 7143047313812579195 3652521378627664059 5744298087798158118 3718083986093285243 7460771527794235991 14469702230419126214 13797748963495945406 5749073542072843742 10941620204005939515 9636349925865594058 12894261523151013581 1535728449815175543 3592861541798714220 9166985397861933336 3885174358720445366 16449319925568016006 11654520008047845550 8729302308183593963 2179553325138819675 6267880327412315022 15632882187897614547 2998063129007838067 3449698582906998084 13619362832312431789 12382436189073313559 2902807532801113022 5152285383819477110 1064599726988155298 3709173946028063514 15275920218027209291 7578044081091991385 8656535292922537950 3378785903628153676 13672687617109741568 3885503809988092023 2865771779718439897 8974975560022576670 10512451826055839984 14276775848226460776 11132341747618563571 885433109421156759 17209691913320264401 2919810460879744862 14875394294800446450 3946718063976758507 14209664777686297765 10126020907184767578 8553125573059132091 10018383625670984086 17846178081692563243 3089034174178802712 4052602445823497702 2831105310501441289 9838376593893195551 5172752314737006923 18132644550383721851 11570584935037700184 2238718202980555409 915334654782273841 6808389868193102255 14355919017854954284 7873891004232202664 16406273605594185820 13163812827427084613 6981336189965309111 15989801813851273672 3176416344377547929 9541729817996579689 10744511178781142008 15818070189763898194 4206171444304172246 8897310153715496783 1131255353568473114 9338112374921617655 10141043961334877081 13179402415540598519 7512270500039409032 15054735336039148129 7269939818784874359 7562429689702011421 13473902375673231488 9524219941365442122 17342208980378574146 6411859032677349049 6813257104940146682 8042699209742619525 9237318299912893335 444994117673110284 15639379297646433995 5437892633632899103 17910685458348388742 9958089716344789541 16796546181596832379 15187536488539286903 1991773240230533290 3637633154776280115 8799983626245816998 13663028633083499902 15104386309473171254 3636441090411700462 1300169316641511869 11984362347537533118 2228668040726345286 9522869553819925693 4617659608203403242 398961658799623012 10754628103032332839 347135135800843675 4011428097938873660 2734304301080157524 4542557499813174577 9913307293976335025 8945338637640220525 12793581495662064367 12888964078015975354 5561092609222930560 15145690915698463484 2604294961110582057 2728094169263245390 4872360956810864512 17439549077471284600 5475673411153935167 7923042435423765674 1355385186714783788 3733208248021564723 18207190120398550706 8359689063971274886 12683266001766504433 1215731157621919225 5375131291938713791 11690777367278447199 11136353420350380665 15597436015279628143 6652881495417457281 5661852575822751028 9827565321544997267 3040121156242353050 14184652070288637186 8826733934190776730 10326004332793783105 18138796934800571060 15334131439416235604 15453640825839046699 4318351042207732140 2074602195033899447 3659937480606311111 7493133732754352977 11399995086099075134 12139235109497582495 3115632190348824749 8339193048610173833 15898094294171376435 10887716734791290541 5804430333896858130 4234379024405415543 11507747430906911141 6873502246097583899 9515621744046521917 6482947132834375527 8294891337436026337 15593228595107229126 12556070409419006725 17859137388963565453 1184300461646321450 16631991958856929706 4275765456844172127 7298304884666582941 10347928107105997681 625482440345687199 7895611432839787386 14976690140153998889 13611324653074376256 10459736173729411110 4350156343978441770 15115946816643624950 876388210521641309 4714425131997452079 99505397577902133 17669121360721637797 2251918143718248325 14223374682350868658 3809795945188489301 9536677972530914344 3445437690537480314 17039150890834039428 14764398991121772268 14477602292081579737 2054113384272094095 14796798416615119746 17047655711355678757 12116713502363446065 1303098030641335743 3651027501998443911 4761120881210370221 16704106301114302254 2691543562903904755 11655428128690516138 13117720227305704543 16999939073827527584 4800039989928612561 18304611051880581362 759270138014122392 18058133255654040070 6685365489886273443 17086660376056369959 1319467210873882884 5165416845129564843 5028771418021402809 5921765867013633187 989161425114414650 5162848865770966472 10316311152433664277 13068267096186735307 7098977823810511371 11211580196878601987 3675653792142690110 7335165830539590635 10339780151306617579 3561673445013093155 17229808643516148172 3574675282464967341 1895266064802870128 3193839467964100707 7998698908326383241 12058586020654558809 9599661992961766850 1702230163993468427 506933246565839080 2811542760071667011 70276475119667039 6582866338095731072 15814827676071749963 12477107661015118583 16678676813398441767 5789335026975740362 5516310490535446355 4761779074386387474 6024658163062262341 13262382400619909142 12965433326931814786 18329572733186185865 14223250826620099692 4112789833672877129 17112393230529061166 12074659409296004026 15627093730049301298 7260733492530998660 13783796846190253505 13562782731974280336 9974875596501001971 13549330171319386789 14028824028712495063 7752670512177509048 13172844727791184696 4840471573479553373 15511047221283202275 13615355807702016564 5761166143377843201 2246216317332526879 15562727674503560305 2224894833109840089 15227917923500528694 4252447614078264646 13199400792131155669 11700654143049780977 12159798399265939405 14550009979738460949 11813975383171960961 8532687299709906037 17593425237208817591 5054183411541084508 8784329080000818050 297752031221980987 9511861130076110875 2301321712722576428 4234578394118474189 6344382084847436961 10635898276521841698 901711360601125225 4634744000231420231 13598414982291850066 4451010019577265317 10631672153393556332 14316672550299852053 390263477586338263 9439626957229577934 13234313180225118419 101
next_genome_id: 10000
next_species_id: 194
threshold: 6
innovations:
  next_node: 17
  next_innovation: 36
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 16, 34], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 12, 26], [1, 13, 28], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 11, 24], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 15, 32], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [4, 14, 30], [9, 6, 21], [10, 6, 23], [11, 5, 25], [12, 6, 27], [13, 8, 29], [14, 7, 31], [15, 7, 33], [16, 8, 35]]
  splits: [[0, 6, 10], [0, 8, 16], [1, 6, 12], [1, 8, 13], [2, 5, 11], [3, 7, 15], [4, 6, 9], [4, 7, 14]]
genomes:
  - id: 9900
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
  - id: 9901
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
      - {innovation: 0, source: 0, target: 5, weight: -0.7688535789621538, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3378431701207814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06213390774495714, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9087965185566718, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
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
  - id: 9902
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
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3664007210195001, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0233816089047507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0198307712720032, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9903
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
      - {innovation: 1, source: 1, target: 5, weight: 4.875922751407347, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7371840814805249, enabled: true}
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
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5755727330293714, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03174994223858241, enabled: true}
  - id: 9904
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
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.003985059834521715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4511877096443029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2199965047159007, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1194145989150421, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.17977219472790254, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7295019952587676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.421282980880894, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9709137794856671, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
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
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1438337496693734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3112241372280128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0456229819445853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04563983610230715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.13046088997334762, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4952626647266505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9654748519298704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7504831188448544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9164428164345897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9906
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
      - {innovation: 1, source: 1, target: 5, weight: 4.816950718071801, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.15155546832117395, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2319860458205274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.442001933638877, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04365088397361855, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4947481392038322, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.19561565975019393, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21009262570109893, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.238386516433567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7022573067767204, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14185458513706106, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 9907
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
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3650889952509938, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00999815922552555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5523405583499964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.056984582330674216, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6455110457890276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4431826305790612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4067378588925532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1089172496134703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5609473435796817, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3726402753372384, enabled: true}
  - id: 9908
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
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1098410698814467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1053502088232237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9708918426157822, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7303921328634335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9910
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
      - {innovation: 1, source: 1, target: 5, weight: 4.002050050409847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9145338668140984, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.43150884472465795, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3570775227409806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3475124914194099, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6688274948290343, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9911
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
      - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7021079808197902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2992589762315305, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9301206252584645, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7426467569862969, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.087725316938137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5816352060424118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.34932195772297736, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3697175054950828, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6964377345788908, enabled: true}
  - id: 9913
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
      - {innovation: 1, source: 1, target: 5, weight: 2.2161261967380628, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9855164410244823, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8835474024995822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8007125514365945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.37270890706802784, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.553193671754971, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.450952155801928, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.38477225004539317, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2836350846408773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6917582702860071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9324106872522004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.614353107133954, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.990580453572151, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4195643849207542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46945834739040454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4204237953379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5523405583499964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2697366463919545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.23723699019883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5773329109494769, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7088406765496083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9430452604319985, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9915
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
      - {innovation: 7, source: 2, target: 6, weight: 0.8255072737464496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2215349925175252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7130066676110927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0749820977084623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.019458463925301428, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5702257806358284, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 9916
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.798395929449615, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4204237953379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705044774415371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7419653628788925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7048183869528145, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.08881644300225894, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.12049072680057543, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.27675514835519, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6728513662726711, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.475890762451997, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7723443673515764, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3689676968730018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5424764296247524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8752754084923328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3592688043166019, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.703128495628098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3712632266037783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05954826541686187, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.034810434913929544, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2836350846408773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6917582702860071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9450081696442418, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.795100031162686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.165258721354309, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.029931914166110574, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.823026150442382, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5034605591643134, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.26381401768852586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.2910993423710171, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7419653628788925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8995551518972792, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33222829247140484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.403716325789381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0998671441812287, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6026481962913097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0058785949783107, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1603926153723085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.680873152277889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5995624490914798, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4456267930909754, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.06803608455849414, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8810719084897239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7517620139462747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0154989070947125, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8633304822448884, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060227992298027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.23723699019883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2361441407103335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7088406765496083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6244826956285255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5030568417152939, enabled: true}
  - id: 9920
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
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.192436590847314, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39503346024562047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4083783004479116, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6324032299355817, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7031560772813827, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.04349664519650442, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3570775227409806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6026481962913097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.882172683785711, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6121820414315098, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5868409976777317, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.68171969870716, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.087725316938137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1617616092657775, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2319860458205274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07460110652698188, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4431826305790612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42334913576317335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6724940917985083, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3667299844200409, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1911927567177476, enabled: true}
  - id: 9922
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
      - {innovation: 0, source: 0, target: 5, weight: 1.209723522949989, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1911292353981625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23820410156380661, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7257508876568144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3112241372280128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2493330874398203, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.157723750116312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.461072429282228, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2862011323168359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9654748519298704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7504831188448544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5424764296247524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7179125673077378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8874199364288013, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.6540804709021293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9866400036467737, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.15925254142726392, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1507537484801111, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6422685787509032, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8039170191537157, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0687683639798028, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1438337496693734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3112241372280128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7023933086932492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36867048258135143, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42334913576317335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5380454554698098, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1019843386596724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7372728698462723, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.49617989277742036, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5424764296247524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.458725298303519, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7306213189187933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21080993392497852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.157723750116312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04563983610230715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04288389999171843, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.029667780459990745, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2509898775791024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.38030418821371814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8664828370738399, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1603926153723085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15130677120986236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.551035809360092, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18998890691190432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4204237953379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3813987379255491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2697366463919545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.03627939674634206, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17998932699120362, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0628450420890152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.43252677776921195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3962589371656886, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7088406765496083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5280717534228976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6244826956285255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9927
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.366887629333916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9914223331963428, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6234837928181893, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5909046236844822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.49919688583022837, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7075858371684773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.081875026206796, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.680873152277889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1070163031202018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.803183054450868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4743369953055375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7517620139462747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6983751397633186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.25397083832574785, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.133837787262491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0274183470600045, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.347742531664748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5141799376125499, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2732943163486783, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.680040767228254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0092549276813116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.29757482985381944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1726531549851162, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4783611461676598, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.673167662049058, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.330072278343949, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2065387558815392, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.10018455104932034, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.157723750116312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1563132909232237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5052295012422123, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.621521557286774, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3730490963538843, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.38000283999297, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7219841673040885, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9864094898641877, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.9196577143904556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8045912886887452, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1738413470579402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.27196720399044794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9124374455450515, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.731898231264061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.19634578307633577, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1546698059395806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1408332948008282, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.655440346751804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1126690354551891, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11799700147987502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6244826956285255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9932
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
      - {innovation: 0, source: 0, target: 5, weight: -0.057349453169659115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.66172287366909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8278271344817224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0620513286496271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4204237953379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705044774415371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4880011593315523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4041924574960682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139137439137373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.403716325789381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41191660433611677, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6859439083367909, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9656544883117177, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11157266607837979, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.652671951019254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4204237953379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5523405583499964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.032128624590449184, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4981772165087583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4665740493076227, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7088406765496083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6026481962913097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5868409976777317, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4412641205768546, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.105579020817553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7207028347608397, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1438337496693734, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.04261125968689344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2633678062853301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4690802904767776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8312549463593972, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2896123034715687, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4176009789993955, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.036231037619665, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9654748519298704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5042630829674626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.02075084179263076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6717258113273035, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.45636401010814476, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1603926153723085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4204237953379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21080993392497852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3712632266037783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12628808533488745, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.26286942642230576, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6244826956285255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8868633568979902, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5002121424869883, enabled: true}
  - id: 9936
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
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.6891561963097663, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5875074283044512, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1738413470579402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3813987379255491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3734403144270596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29909199200890024, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6296243268987034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9965794942400237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9622287550803619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8321821760434231, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4654118455385481, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3634386429778245, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.087725316938137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21285137991885675, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6277962167086593, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0362966060679841, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.617231268394137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4431826305790612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03938624478303687, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6683290090342507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6561935553744178, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4743369953055375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8381188048483109, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5438780166772745, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5624418371101696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2862011323168359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.899086876604374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9654748519298704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.399255820472216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0274183470600045, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41732982398949287, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3378431701207814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.42754529242524353, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.07852424927114554, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1738413470579402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21080993392497852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13052947634637946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3712632266037783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.1024697727020414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9351894479696781, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11799700147987502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6917582702860071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.010578430415551, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.087725316938137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8134974824710608, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3215511392397503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.016559401668243268, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08077936953320775, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8255072737464496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2215349925175252, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.23712005144715387, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42334913576317335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0743582819572155, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.965208432477386, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.135058801620915, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.527274029419833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1911292353981625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.643915482655188, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2998100229759817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3570775227409806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.375670028251488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3741295644131173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1033327213817907, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.36035486225867186, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0067916352713977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0274183470600045, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.369512195798702, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.661466568218412, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46945834739040454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1738413470579402, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5374273650353314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.558966686109995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.788015574133742, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.206590659612266, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1551587258507166, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11799700147987502, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6244826956285255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.557448946102393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3948267098270566, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2845661644758588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5408250024668516, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8422201801548983, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7082091265264694, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.33950103277130617, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0749820977084623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.443610591291917, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2299110283432984, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3473628822945023, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.02877002460609901, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5837227920740291, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3112241372280128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.000979512461196208, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5909046236844822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5466695739174081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7504831188448544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9947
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
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.004703443325946133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5909046236844822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33693573779021324, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9187465427105589, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2369431977142393, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7303921328634335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0538293705041468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.680873152277889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9805800362216193, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1070163031202018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.926011107816231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4343373833859117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22558916496777992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7517620139462747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6983751397633186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060227992298027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.299776937235309, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.68517368233074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2507406006581326, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19560281993135487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.680873152277889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.926011107816231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07336584611129116, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22558916496777992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.797309602060221, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.3970281143694825, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2836350846408773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.68517368233074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.903274071270828, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19560281993135487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1094135630202675, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.15824070408870122, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.106109428311394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9278465715240527, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6144426701525594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0384789144861835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.903895944281613, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2191677888178698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6917582702860071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1598723039800949, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19560281993135487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5424764296247524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8231903200905138, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0994666103247307, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21080993392497852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3712632266037783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2131395753855647, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0247035461876897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9341820883804477, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.557448946102393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4343373833859117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.32577401730954136, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5909046236844822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6983751397633186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060227992298027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6528350434158066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1179266917364419, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.04364820137990433, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2507406006581326, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4204237953379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705044774415371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.21550095241341, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04563983610230715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139137439137373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4419835491138353, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9654748519298704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.347552334616456, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03728179031911205, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.916534593384577, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3215511392397503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3112241372280128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0749401481133973, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.641892068427125, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04563983610230715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0749820977084623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7081892606950547, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7504831188448544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5134382006265406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1358640265069923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42318020146891744, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3935766700379251, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.41270058396354237, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.2975864343124916, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6094811313727864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.28863352555939237, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7281440045904158, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19560281993135487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5424764296247524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5789552788427788, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8791432862672939, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.1555225312681503, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3112241372280128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3712632266037783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04188519932602659, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2862011323168359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9654748519298704, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7504831188448544, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.557448946102393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.43252974479769746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.6311899266558565, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3741295644131173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3063132045789993, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9958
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
  - id: 9959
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
      - {innovation: 2, source: 2, target: 5, weight: 0.1967725977404224, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6461926892152035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.28609222035207404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2752764575787157, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1154830649804497, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7078305525956867, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.14422928549335656, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3570775227409806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7303921328634335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5639272234026724, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2704464376215878, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6178152067931499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.09620630803856622, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.22726885835723132, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4743369953055375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21080993392497852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8495603284556275, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3133366014471617, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3315312451115725, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.133837787262491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0274183470600045, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3822765156716703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.680873152277889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.7400526849014595, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4343373833859117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22558916496777992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6021234267270347, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.477075602727614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.8539481907432425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2507406006581326, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3378431701207814, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4885122384653106, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4743369953055375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.154505163950988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3734403144270596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.731898231264061, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6296243268987034, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.326207737975105, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.523621859164837, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.30733545652625455, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15130677120986236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8297945186039857, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3813987379255491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.154505163950988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2853522790530649, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.04277374068765277, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.829469209545745, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3651658086833651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7203143954855488, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.086367924625151, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9594950825318558, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3364293876566151, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3677163342606274, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.592263136092912, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.44144664319852045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8939011447551897, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9526478134894375, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4595064776464999, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.772761037819383, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6717258113273035, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9965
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
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1603926153723085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0899179848773124, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46945834739040454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.144959853895612, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4204237953379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5523405583499964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2697366463919545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.23723699019883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.4095174657357923, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6244826956285255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7598558536989666, enabled: true}
  - id: 9967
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2464734599393013, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15130677120986236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8933527351280597, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9494996221270099, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3813987379255491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.154505163950988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1681609222372158, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3741295644131173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42334913576317335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3651658086833651, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.047524279059481, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0959508547533248, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0274183470600045, enabled: true}
  - id: 9968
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
      - {innovation: 5, source: 0, target: 6, weight: -0.3180871193772288, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22558916496777992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2697366463919545, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2390809445564823, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6933774024147025, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9691176032033011, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3005845492960569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7088406765496083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.68517368233074, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2507406006581326, enabled: true}
  - id: 9969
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.021235576781746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1911292353981625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6029006385260244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2628943980756404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.606068118380142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8571133835111318, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0749820977084623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5907241186796568, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0707562290451111, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.11983010214831535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5228481895569104, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1603926153723085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1974064828760551, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.72961804202717, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1150599153535368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.027883674461084258, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7088406765496083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7303921328634335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6244826956285255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9971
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
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.282307971959556, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.26726609297931936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46945834739040454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5050758371794709, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6035819138859578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18023435174664076, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1738279529815259, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.31188065582418034, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8200182824746354, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.23723699019883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.733103686688317, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2594722014565396, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5192482652387564, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6244826956285255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12727983989604286, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.25667350345149564, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18711221720347138, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07297408887947743, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42334913576317335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.015593191277094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.557448946102393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.106547976688418, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5909046236844822, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6528350434158066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.20750169984257316, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0067916352713977, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7642017735496711, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1603926153723085, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.592332552260263, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2328998721602346, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5090561840618528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.18998890691190432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.215197826899588, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8844009792430932, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.154505163950988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11705484970429592, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.8197171838486694, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6494240673184073, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6020663863410254, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.125109923078434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17397475800975765, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7088927157246518, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 5.052516710878199, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1911292353981625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1270807737207151, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.04142488432886693, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7419653628788925, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.270057260250961, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0478520848940134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6026481962913097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.02323463874979, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8404299187815751, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2433838001809843, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3712632266037783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4690802904767776, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.5366939542125402, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7169632075773608, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5968978855115226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6005102576491612, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.5843606276445454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.578679858918039, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.304873180132305, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4204237953379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5523405583499964, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23852743507070487, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43966472396451656, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.310592548876926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.595129914671365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2890648024856013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7567468582626881, enabled: true}
  - id: 9978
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
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.652671951019254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.48033989836368296, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705044774415371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2734256944437441, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8860563995592017, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.03065428163556455, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8139137439137373, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.12904594181685014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.403716325789381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7096507917736552, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.19560281993135487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5424764296247524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.742138213057218, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3662083561135849, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1885278638802261, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3712632266037783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6730976600014952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5766492927912664, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3853894772536226, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.4774085955834778, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.8876087092777025, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5905016378683068, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3032419968733743, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9571559650523264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6372169262363777, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4994641001982805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1582415696540669, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.05854238112373067, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6728033265339843, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34563135852867477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7303921328634335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2890648024856013, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6717258113273035, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9981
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
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.819342297368571, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9835905647283916, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12518977600704023, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5418398197575255, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5580556957964377, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2225354505389752, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.07825215060216062, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42342150664165434, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.493792446129882, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.491530906716971, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5042630829674626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.45565193561973, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0274183470600045, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2723537774462566, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.175174814322908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.1692693921951214, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2319860458205274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.040912182157366, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.02950263361515182, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4431826305790612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9104469390384475, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.45201383458829014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.694019154239015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2836350846408773, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.918560387087002, enabled: true}
  - id: 9983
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
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.417446392474632, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.848505904406244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.27027508552434387, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4743369953055375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9009013468409498, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5038429829210261, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3741295644131173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3019613856808989, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.4424381971638518, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7982626783022975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.133837787262491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0274183470600045, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1962125877991447, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.680873152277889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2859733224040898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8881685775417771, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4343373833859117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705044774415371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.989413728397174, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060227992298027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.37950484251230476, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.403716325789381, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3037186216679031, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6456480529222639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2507406006581326, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0538293705041468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.680873152277889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1070163031202018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.926011107816231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4743369953055375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.253242567879861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8368297442692454, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9992448275042749, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060227992298027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.133837787262491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5062636371467424, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8371228074181228, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5776648516943856, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13064894034739383, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8860255038947343, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2319860458205274, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.45283826757582457, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.988549474448952, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4431826305790612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42334913576317335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.23723699019883, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.03602818285938317, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7088406765496083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8432285844054603, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.5424764296247524, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7726063889720833, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.45279124734142195, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21080993392497852, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9147460166904915, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3712632266037783, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12016919691171024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.685216429205174, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6507929359463328, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6917582702860071, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2419260825924763, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7071375058102748, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4743369953055375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.11914995055477792, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.35653902463809695, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7797412723381546, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2362293857210562, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4742867703732492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5898530941322635, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5736043820666458, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4056605244948538, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0890976184227337, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0228676784943944, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.1647865910378323, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3570775227409806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7303921328634335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7608858649475736, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.232390312032403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.25031469378041427, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3964935474137101, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25400295850991306, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.286837218690109, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.24804947527361323, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8803912939055617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0711974971087885, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7250478470374384, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0538293705041468, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.605015247095903, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2455949582670125, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.926011107816231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7517620139462747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.265602392570516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.10427160925649862, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.215583233932958, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3207191529742066, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8932949679976703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.680873152277889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8032008371002572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.926011107816231, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5281163774623487, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.22558916496777992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7517620139462747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4971461868191914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.976225197813879, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6983751397633186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6060227992298027, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.477075602727614, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.44969835570027006, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.0472331919578033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.089020615331311, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5749463753995128, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4102852029847326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2674575996945079, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6215472282639101, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4323757892171429, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42334913576317335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11959518592269247, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.21004125552668246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4351117224699099, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1705202151567442, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.133837787262491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9875279486059843, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7263992107551624, enabled: true}
  - id: 9994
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
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.6502874369810963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3221268432490496, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6669456201278969, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3862907330418254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.08762379664011312, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8740029738008319, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6989907702650072, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9332555544575085, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.6088233437430421, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.7088406765496083, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7303921328634335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6244826956285255, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3497957583490106, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7009226770201986, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.557448946102393, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.27633135336456943, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3596380278552688, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.23647146993136658, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43764503315437564, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.04563983610230715, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6528350434158066, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6327051172819047, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.553555352482786, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7336731969911687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.145329023424999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2278105927108578, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15472720266843665, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6991573431806305, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.769209831375658, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6444064199483244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8376715916492639, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8129909579888104, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.39469169290781725, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2659615142051246, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.8487362868350796, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7303921328634335, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.38204453179940234, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9204000323980941, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6159931638708613, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.087725316938137, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3849802631948047, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.13684215606125633, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2353240390525762, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.028324404562116323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3268625168456345, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.4431826305790612, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.42334913576317335, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9965794942400237, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6427895492017746, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6476626928064483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.795100031162686, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.548520757956002, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.652671951019254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9582603834901324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0088279313017592, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4204237953379434, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.705044774415371, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.42236701049539005, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.512869029902725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3054449187414279, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.941498479433077, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.499352946871229, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0109892052504768, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.08552771004361714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.9138526959255673, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6026481962913097, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8975774313864349, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.8679173740755157, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.130974039682281, enabled: true}
  - id: 9999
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
      - {innovation: 0, source: 0, target: 5, weight: 1.684473966814932, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.765986715951735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4845620938522195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.46945834739040454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6370474110814341, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4743369953055375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3813987379255491, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.154505163950988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.704874620041362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11451254051927628, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3741295644131173, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0628450420890152, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7504385706810338, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.17824881159449674, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.213402061417296, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.14104920609022079, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1312810375706772, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.859462263520269, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3991202685730597, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5933555226539714, enabled: true}
species:
  - id: 113
    best_fitness: 10
    last_improved: 78
    created: 61
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9959, 9960, 9961, 9963, 9964, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998]
    representative:
      id: 9802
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
        - {innovation: 1, source: 1, target: 5, weight: 4.551088552280104, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.3215511392397503, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.26029565156642254, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.005984356324787665, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8255072737464496, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2215349925175252, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.38550040027087973, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.43119851315775326, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0749820977084623, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.16525129704788888, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.5753818831946105, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2200849462582186, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7368760458014937, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.796982671931358, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.16449458858528954, enabled: true}
  - id: 191
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9965]
    representative:
      id: 9862
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1644271279488585, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.680873152277889, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.3525568776471545, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3582940139452867, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.1808800274909852, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4743369953055375, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.13171060819700092, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.16305167573436496, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.4424216723647658, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.3762018785281396, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3741295644131173, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.04132974347294878, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0241666875348856, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3765148846534139, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7743166231561482, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.507480068320432, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7734313586671271, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6832947635976055, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.469216778065292, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.9548286180201129, enabled: true}
  - id: 192
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9925, 9936, 9987]
    representative:
      id: 9925
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: cosine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.49617989277742036, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.5424764296247524, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.7335188720380451, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.458725298303519, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9325981618030568, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7306213189187933, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.21080993392497852, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.558220301325124, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.157723750116312, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.04563983610230715, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.04288389999171843, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.10912118833322015, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.3815012691474609, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.029667780459990745, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2509898775791024, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.38030418821371814, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8664828370738399, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.2080534783897354, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.8568722478050275, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.26757941107542, enabled: true}
  - id: 193
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9958, 9962, 9999]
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
# checksum fnv1a64 f0d5389262dfa07f
