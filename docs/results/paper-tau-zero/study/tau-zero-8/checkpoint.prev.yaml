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

rng: 7282445615383707567 2461395575100914993 15555299074004546950 7716450809966607030 11750385770407075335 11178127431487561653 8175026664920224761 6101924402229965020 18137922616493330957 14079982475074967041 14554974278716232891 11327087426192259933 7147420597511271229 12942228011173049290 12525344175159107128 3653836039321806015 3654818821354210507 11151248287321273009 3088858613250791301 10398150520056219121 11317217547126124700 8579607394755402534 433556771281511040 500291294817983718 13882066069263893067 4096616360085019944 16212159479680797761 3133945578139777092 5515491797876399964 16749101408948049604 17635941511171993228 16811653815926101710 11559393930556558083 15402910977902590884 12065634352349242154 17333482213056529334 16830946248738134337 333166986058992605 11835692752698396836 13539882313139545155 12689173448712984668 12808967632720541569 6636886344901901008 2403957805122642837 12789289851570055396 7526176552453594788 15008256461584896848 14961064564692522722 2015960800309938742 13431783660873801695 1964645732824680945 4099433568710846721 9606947618578319139 7930105031407534050 1183522698868880464 7823007223691385272 10122278470778720598 9575248986986250250 9248155409769787422 13970814269279643384 12964883846792298347 7255215228626419773 15238188492277212715 14781077404063548754 18342176419716482261 17531033124313741631 13237000465562470596 2633922101861271705 10693929644529103101 13607811293063748867 10021702026494746321 14525805284478956370 5944801537501687120 4022021358619469326 17638307965351829274 12732856847862483757 3461615042434547763 3182400471622091748 4283524353108200240 9851998334964813037 3106899042904560406 16867874172321199697 14254379825356545679 17871038836252651416 15382292566605696166 5476829683923911795 9690257514974144047 11897235709670620047 14281299590406300625 8884470703598735132 3207980089253379038 15491872413632555954 13482724462048634698 14561633539204648276 10877074650641079039 1334024516024076453 5898346436667730635 477338572348340985 17775728119165385516 13801674915242101339 4925990472738899954 14723659097007469237 6900973057117260186 14523992451404880106 5296450063499361403 18188890222608021040 13199627980109459039 13657831556557840357 1289710020570096497 1042307740367142257 12633258348831806478 17890564719357377575 4133621267980827851 12367045890273120059 7439632865338230087 1402963362431272685 3247796060189300197 2126488114098699181 4417781032863681965 314010583463540557 13729924399010169507 17897951669409993889 5581808405511668369 6094958180487685226 15402712208690220958 7824412517236540876 13380502595029666908 9083330156359920284 3428323546964028995 11526573321735352780 11334347414474040613 1924290664884875613 7188554317793054415 16692290077046295115 6737529313936887595 7438464656999949027 9560715798248366782 3026135490810321848 58102211026211615 4572223571453625715 3993171088345310531 10653618704775603004 7165592972136771734 9930317173180133320 10674493921466109582 6361881930382075503 6908244060089626356 3728967213232639217 9899903564038587358 10275559050632798921 2105926500773298916 585695559785280063 6003141799727680406 18398070925172745501 125935303905448755 1631758461321098729 5232575022209055055 14918546331169177251 13650720923228419383 14444973401091168524 5348526655148144938 11351866777619024196 9539012572575908441 14042528328393991093 10354104954551119228 5150523515802355427 580499871995008690 14235726257717251856 8282497497435009870 10342095125594141720 7610201483720923335 5961165397598355420 3748004035175808930 18281627961864425825 10361198443908136407 18150033981678890951 6950088574469534723 11624423535848831603 17238523523425959934 17870649559760955104 10878957243759722823 3345151312326933663 8015068607560606923 6457893786734783418 11040685721855802608 8914093139477737774 1220969189241188839 16703940290567457320 18340695845985205566 155643034922226056 5917499457058360367 6873731568400118297 13521916071803749931 15929730317138069421 16851665468189097457 8039885084051279786 3513963683378212086 9510456710655365974 15679976208790525805 9013377053667687060 18149533328800039681 15047874174427426758 875199029675344870 59587154635502772 4164990750524530572 6474945830597699873 14227236097322870176 7593952384116815429 13233057817671400791 6699719136958034831 67500222177023892 8485062407989269608 1734559374801751048 2102950175389899220 197513055770818353 7381890424349774307 6300797145809984190 11296730835692996828 8620845726926769275 1357508424457487776 18006825215572520015 13267984377151467586 9777991330481146965 6869541666103416035 10506780907472423300 430491413794034375 1781525990735523511 8064372996675961175 13193506066809388502 16201734258986048056 13483719383124838362 9126434773407777085 13237246676786956677 1532299628336892876 17092211515714626241 3365785222255174225 12251557404826341434 4471692564302074433 2348407278561483840 12759282838816657691 8204098957232015511 14015876893624417003 8378824810697751037 1191056129756422065 5490059600283472613 7341747472128140899 4039084567433797887 17211060213400126333 8900022253746683041 15583738911260501185 888817536016539493 6806435771626708870 13086812185151072005 7326070635278015832 3714085136340034384 2489123136017601037 6465085437173369733 7805278574264261358 2482643299035008846 3123848118045257105 1878987313973853446 466101382861421370 2596115232194454039 17193165612834525424 6412133200195357896 10686940557200531819 8087443381398604631 3900040055699764410 15012635392186841906 3863075025311605715 1417527262988350722 12605149478299799699 9775016333355407368 8218997047634380518 6274428471737446696 9807193348465030894 5178056172251235398 16054129200768215342 18269431564465971074 8902610207728627638 11996402699580279971 10502367622858465086 4875452202619771253 12904567897163949773 6951889059024328858 6068335488962415248 11423475582604764414 17228656107506892974 17995271865724509202 14365505081477990966 12757184101100016388 12269288006041822324 3004747352702035188 12280831217420782371 3963001990839111568 9278717505124914181 3586339650866173553 6694234287436473127 6218369599316748029 6670888186260227426 11468386118091455667 2346889755754313033 11330827739640977144 4706910813793475358 2325499639448839325 1314530546751328531 16319637110073161252 9194182536694131195 4056548848365217506 7083707820647098651 16876180602602733047 16132301400723674071 303
next_genome_id: 10000
next_species_id: 117
threshold: 6
innovations:
  next_node: 11
  next_innovation: 24
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 8, 23]]
  splits: [[2, 8, 10], [4, 6, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6001715996430175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829739120896817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.374926246934983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.493248330967147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0855575278804555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5304471198158108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27817182352448255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.662249272721074, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.152799944778119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16125118409831637, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.05815566807100192, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.493248330967147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2565976391539277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0855575278804555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9851635932929439, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6243149394060384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5304471198158108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9116325022068141, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7357517163705591, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1168957883238686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.213258448411706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.01154350947042073, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.152799944778119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0032618122707568, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46182099409297095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.32872682526212, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.862657961521242, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2565976391539277, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2680568655635382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6243149394060384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5304471198158108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.27817182352448255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.1523119729248856, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1168957883238686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.213258448411706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4436583242204015, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.152799944778119, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.28070689266502985, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.157835931011823, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.46182099409297095, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5844359122946032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.309396275506927, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5304471198158108, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5341156231896995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1470579187957946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34996327475842104, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3150220511760158, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.374926246934983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6803637558350495, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.29177127350686277, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.493248330967147, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5773516807895314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.0855575278804555, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7829739120896817, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.1168957883238686, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.213258448411706, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.17457395478015414, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 7.502608292940594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.9345347113881772, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.694142003821153, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7010488132998518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9068833898964467, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.36199430866596627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6906118267785724, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2692552100116448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5830155641538185, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3211521234341748, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.374926246934983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.015304864985362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.024722084298729463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6001715996430175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0350677906652868, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.583169047717911, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.12788222121852177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5038088547034697, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.9022024083638236, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.395333655056211, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1123301671545964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.24251453276796034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7528139681905115, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7434225728986938, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.6001715996430175, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9566440795582455, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.2599186247528618, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3948266117497758, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6732420991320736, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.711863020409771, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5374592929687413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.728494694617058, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.05618379666961515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.374926246934983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8330515629055066, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3593099284072454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3376492911147508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42408460990589736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4930265197282118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8630284785942031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0836628327079492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2297360909218278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3467060870833754, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3376492911147508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23130424300903935, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.983722915005186, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6786001155991672, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4930265197282118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7808248363047621, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7413920650642359, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.273150419705315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8290030127224844, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0227919465193334, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2692176795987324, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06217464576516557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.473682706916022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42408460990589736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9168793783473932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3519035163076816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6795840174345981, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3625058459319863, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23689210804722116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.449914034485415, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.06217464576516557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.473682706916022, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2989480481878193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3519035163076816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6795840174345981, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.273150419705315, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2297360909218278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5537111291944168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.3286667182918572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.607124115217216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.42408460990589736, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3519035163076816, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32098081412654383, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4200419753286901, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0836628327079492, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2297360909218278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7257715975067047, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3376492911147508, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7661400269513708, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.057487108235643736, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4930265197282118, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2036266805941811, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24854212427346356, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6795840174345981, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3595830837109796, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2297360909218278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3005874899814359, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.126389998464572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04711685595983872, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8203970066740285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0231223010449382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.444336893139913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3086173191470805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641411125468341, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36861287172592627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.017686144646544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8451231302994453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6457758651153729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06534655067922857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02101015153892466, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.126389998464572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38637849691494086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0948724346668772, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8203970066740285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28543975824012735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.444336893139913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0047378392708433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641411125468341, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.17600329045132868, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1023009954050567, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8451231302994453, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6457758651153729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7279251314294791, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02101015153892466, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.117520979028551, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1090479275467686, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4607550973013497, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0231223010449382, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.444336893139913, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6910539067044257, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3641411125468341, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36861287172592627, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.397228064616308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.994465352926886, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.3689031305369292, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.020324907551755977, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4552786229119564, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06534655067922857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3472030879577679, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.126389998464572, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38637849691494086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8988144343651271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2308945917086611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5572608471702378, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3086173191470805, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0507419389153516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12800615420532402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2180880614193175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.303533056520513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5662941315319645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4281623690636319, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02101015153892466, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5101516151625025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4826343736422793, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2959945226662533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8203970066740285, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28543975824012735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.713135502402947, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.661046686466427, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5687602428286134, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.47351643072618677, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.017686144646544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9445088166020459, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.07315466136936999, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5662941315319645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.06534655067922857, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.694548036239473, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.02101015153892466, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.449467622678397, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9770963864124804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6670289633496009, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28543975824012735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.737536302458837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5235700579821654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0507419389153516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.5701158830565767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.8808228839093104, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.303533056520513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6020920821115684, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5192779450329541, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34102077349131593, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2155859240453424, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9770963864124804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.38637849691494086, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.28543975824012735, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.737536302458837, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5235700579821654, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0507419389153516, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.337566713484992, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.017686144646544, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.303533056520513, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5662941315319645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5192779450329541, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3238084414509829, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3621169615091163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.493291679516442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0912862475942626, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8458177291733574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1718074467796732, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.458527894744055, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2113763317511386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2414654311029154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3513562517862207, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6735788220635459, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.103289995864928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.939273686944821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6934277465909131, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3747289370802898, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5652011416108935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8458177291733574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6099161340647765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42283595406786656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9009591113875786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.899967289379825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2113763317511386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4880357137617062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23214836859345173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6024069146266818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.258526304805945, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.411655766794804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.545240094573177, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.345569815520474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5652011416108935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8458177291733574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6099161340647765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1256151421380018, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2113763317511386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7139776103500601, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.0231227208349698, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6024069146266818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.103289995864928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.411655766794804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.16036822469900558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.493291679516442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5652011416108935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8458177291733574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6099161340647765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.464791200908893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2113763317511386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9999286841792407, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23214836859345173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16054312324231246, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.103289995864928, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 4.411655766794804, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3621169615091163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.1695237133430012, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5657699338335738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.03879512530293927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5652011416108935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.26634358643734357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6099161340647765, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.464791200908893, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.162185432747006, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9586414511553092, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.23214836859345173, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6024069146266818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.6363661990089113, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.092749290704575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3621169615091163, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8446055829964645, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.493291679516442, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6484797632660471, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8458177291733574, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5000021575228231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0666061915970737, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8008702821980114, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6137629746206108, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.2113763317511386, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2414654311029154, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.34976159462901424, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6024069146266818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.845614680261056, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.939273686944821, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.082735995984555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3149629330412966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0720367455864632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5731075049594905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41006458952189995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5896763562182756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2330633133503512, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7086586236713717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0977093220555245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3769245079277126, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.18793375055852618, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.897511811383803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.140179554787501, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.5731075049594905, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8154739780032065, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9712246403536053, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.211930060061318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5898896127742759, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0433494323196868, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5896763562182756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1019578310722349, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.9459634357479887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.124328233934793, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3149629330412966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3402680298736755, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3688105956473149, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2817263133154848, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2656746279826688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29806398025510294, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.082735995984555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7861697076662739, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3149629330412966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9553223340900394, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2231651697887178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.005249602078034599, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6900704011813954, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5896763562182756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.618596924194691, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.082735995984555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1403129233369114, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6260730824763672, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3149629330412966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4951826390394138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9492021348364306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24465246852536104, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2231651697887178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5319672986383246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.6544852334972866, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41006458952189995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2121673270352815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.304534100070745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.29606593930444697, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.4679927068420304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.961844703023046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.227026438543049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2231651697887178, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.08096557800045961, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 6.56341108276146, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.082735995984555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15596161248222962, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3149629330412966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0720367455864632, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1092523830704568, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6405699399591707, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6190782916448627, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5896763562182756, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2330633133503512, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7730120486316574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5342295813923037, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5466835551667828, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.3149629330412966, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.895143397065918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17635126402727763, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6492592394929213, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6728695638882976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6556913341663022, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.7730120486316574, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4831974731433724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0922365058175098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.6367352848851437, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2831794558114056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0037683067844594, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3491860428653612, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.423345674518019, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.41006458952189995, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.102296381092446, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6718788465130823, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7068954793811542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7373939024640022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4551971208646604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.425172251564164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5018418206270778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5619313832517132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2902157491023175, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36814733984610615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47012829000726974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8762199126970238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08690122354624591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10890338931830068, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.327441020052624, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8831272509511358, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2832823659533026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.4076750027713789, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.907995019760374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1236753409890459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.871034841790948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3875291142768728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.39842600422400604, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.0794770898567325, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5076363511137382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08874230461318855, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2758337117012991, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.6870622818819434, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5109521228546812, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883039058502452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31314184375693044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8897724673408534, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4143321580533341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4601747720387296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.502103207458061, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2902157491023175, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36814733984610615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6281196883580903, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2078420656147726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08690122354624591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3482870520759844, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883039058502452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31314184375693044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2832823659533026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.12592896451340063, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.907995019760374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4601747720387296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3716942546185369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3875291142768728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44470209959352985, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.7867363107065835, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8283182681368635, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12376945686788765, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.341777947692547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3954248500834004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5653274737340301, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883039058502452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6531883950851833, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2832823659533026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7800662738169502, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4601747720387296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.871034841790948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3875291142768728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.565628476744642, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 3.259410764036474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42145781873870536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5192105246144582, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8721100452514847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5653274737340301, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883039058502452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7373939024640022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4551971208646604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.425172251564164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.051817217054295, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4601747720387296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.871034841790948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7926459004496531, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12146684457696105, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22292019732444102, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47012829000726974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2949487415216566, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8762199126970238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7233613332249192, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10890338931830068, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7068954793811542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6073159217560795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4551971208646604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.425172251564164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5018418206270778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.42234877151881167, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.2902157491023175, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.22640527465107552, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.6711902963003773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4585143078131066, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47012829000726974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.3723627624327701, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08690122354624591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23960974238544458, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7068954793811542, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31314184375693044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4551971208646604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27280199619155887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.907995019760374, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5018418206270778, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.871034841790948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3875291142768728, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36814733984610615, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.7810940013966974, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.42145781873870536, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.341777947692547, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08690122354624591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10890338931830068, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7883039058502452, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.31314184375693044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4551971208646604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6098947405096127, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.425172251564164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4564411048693589, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5058656378327189, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5619313832517132, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.023168684985535093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.042458378553235476, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.18924818649343333, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.3072201417342577, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.867752329816019, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.47012829000726974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8762199126970238, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8721100452514847, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10890338931830068, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8142157446361062, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.623084303698716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3071608173605425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1058571066166807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7180843270210677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5667850201700654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.73466074100508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20497106438648083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39945603044750216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7762683255160314, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.757714986956809, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.5304106929924055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3841572339246815, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9412024412269606, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1058571066166807, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.9286344110481926, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7830854209558311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3850606097053266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35381651397280184, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.029324198186685, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15817850157575483, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4273643533697165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.46122930962890835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.086077604779101, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4340689353836109, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.295882747975057, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8266432660673414, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4603850508034406, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7180843270210677, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.015592202910239328, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.26738314088212406, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.774249962818622, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.17194048604481174, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.20497106438648083, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5667657017053143, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0930363281594513, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3071608173605425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1968401217390656, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.433229025263096, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2414256827225505, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7830854209558311, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3850606097053266, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3982725510926169, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.73466074100508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0904775063545267, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9808331104424852, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.732225722924271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11553830907852164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.895312507157361, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.3071608173605425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4600932782596632, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6874110478909117, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5667850201700654, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3175735313708649, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 5.9647133151713385, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20516146893975204, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2647973741543987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5020628825108318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9107357301663548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15330563886432158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5120640097577088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.63361326986041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.108680961431275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5276429854282005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.10122514459321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.646692170023302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2978987271339237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9040651483495499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3410466605645395, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1881142543660046, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5458182410058403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5120640097577088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.63361326986041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3043493686957892, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13147259412314533, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8237833847539856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.10122514459321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.27551417872738226, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.646692170023302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1460644080875998, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8915956520311457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2647973741543987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5020628825108318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1071659145416812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15330563886432158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5120640097577088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.63361326986041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.108680961431275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5276429854282005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.10122514459321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4067677403516008, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6995442057144923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.4905675076088194, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2647973741543987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2979436527398502, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.050636513448883, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15330563886432158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6302933137361433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.63361326986041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.964182300476403, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.278346414762972, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.06096694559968174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1163714928367225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0958931556391414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.879496613814472, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2978987271339237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9040651483495499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5020628825108318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9107357301663548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5458182410058403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5120640097577088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9451787613494893, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.108680961431275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3784842992695427, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45390610828731454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8504118339661575, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0958931556391414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.721123106608398, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.0868047872034533, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.298477499608693, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6897026048326758, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5020628825108318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9107357301663548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5458182410058403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5120640097577088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1104038033734294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.108680961431275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0707270834345404, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45390610828731454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1163714928367225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0958931556391414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.710880562826352, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.502852217717099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.5113109226500963, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9040651483495499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7177690613267729, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1565268516471068, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15330563886432158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.39973523005372724, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.63361326986041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.108680961431275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5276429854282005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.10122514459321, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.371348458305927, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.646692170023302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.945063560023234, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2978987271339237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9040651483495499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5020628825108318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.802933507903495, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5458182410058403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5120640097577088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.743646034208954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3590424692856703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45390610828731454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8312806253170002, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.035349298582978195, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0958931556391414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.646692170023302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.502852217717099, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0595268384294374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.625492307612042, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2647973741543987, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5020628825108318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9107357301663548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15330563886432158, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5120640097577088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.63361326986041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.739431405156159, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7029178971284634, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.03230608012043201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.170327514373928, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.646692170023302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.19479873953377946, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2978987271339237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.7541365261309476, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9040651483495499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.5020628825108318, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9107357301663548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5458182410058403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8359429912807508, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1104038033734294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9208347080014541, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.45390610828731454, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2860269875466519, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1163714928367225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0958931556391414, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.646692170023302, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.43755408743496726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.8915956520311457, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5508829194818365, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9040651483495499, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7108645208228874, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9107357301663548, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5458182410058403, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5120640097577088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.1104038033734294, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7825139939735468, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5276429854282005, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.1163714928367225, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0375477862718427, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.936496559280768, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.45188448897038014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 3.2978987271339237, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0174296324106826, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7196593887945586, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5934444285433877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915082340263413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08648004333205561, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7042975844759032, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9012627255240746, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.558236161289637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.456466430217833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0985450694283607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8710674629019337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.308197535696531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.000666110816112, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2368956677607756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.18791269078605577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23347237131650034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8039581452086213, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3400120699782892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.64462281303791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5934444285433877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915082340263413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6874580584978698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0693075902415643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2568197640294194, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.558236161289637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.739227611880465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0985450694283607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4136212258380583, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.308197535696531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0337115249967346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2368956677607756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5069494515299195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23347237131650034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.11589112619796837, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.30534176585733924, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.64462281303791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1732074618350414, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915082340263413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6874580584978698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0693075902415643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.33040543429772273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.4889201403768983, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9659953605267986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0985450694283607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6927490159960078, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0355909472608702, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4978437083298295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2368956677607756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5069494515299195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23347237131650034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8039581452086213, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.615432849592462, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2645046297418377, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5934444285433877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915082340263413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6874580584978698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0693075902415643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10469363674695045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.558236161289637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9659953605267986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7614723599978808, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6927490159960078, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.308197535696531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0443584505814838, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.383785250872708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5069494515299195, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.23347237131650034, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8039581452086213, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.009879220306315717, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.64462281303791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.5823446717138694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9915082340263413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6874580584978698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0693075902415643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10469363674695045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.558236161289637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9659953605267986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0985450694283607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6927490159960078, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.308197535696531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7689807678072089, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2368956677607756, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.706807678206424, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8157152853200855, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2055824477454684, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7103798738179297, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.64462281303791, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5934444285433877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28635455881662164, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6874580584978698, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0693075902415643, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.10469363674695045, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.558236161289637, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9659953605267986, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0985450694283607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6927490159960078, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.308197535696531, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0855793538346676, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.131575746885038, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.66785651058396, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2978319869047579, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34910667957170466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8039581452086213, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.8469742203688075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7779148057652285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5275454912562803, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5354507047330319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.669468633444872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.780729992950076, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4958713181084539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5545791947980792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7729481343335352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.669468633444872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8263771105941016, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3347054182205116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8934891573233991, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5354507047330319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8873358276413437, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.669468633444872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4958713181084539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17337224516874916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3978567645273838, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3029811432224535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5354507047330319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09392936013725062, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.669468633444872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.39306054433027415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -3.4286924827832714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4958713181084539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.36688820875732564, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7533322995704277, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3243055037023486, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.030354331492845166, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -3.012858752223409, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.1790522102909105, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4958713181084539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3029811432224535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19350919907436342, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.09276268948948638, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.222654241683914, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2615745880633477, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.944077837426186, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1938076514532923, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4152951984716019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6459845569560009, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6841802810430035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.304963617767779, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.2567208729475134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.25676802881202393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9767898375863693, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3029811432224535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5965259825534699, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.669468633444872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15547113857066308, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8966428752703983, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3522265088334575, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.516107434904536, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10381675149447395, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32531861909329385, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3029811432224535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5354507047330319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.45135825365863613, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.669468633444872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2575142613952477, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -3.552143063450309, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7987929408810465, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5074741291685323, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4958713181084539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3029811432224535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0440402672944924, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.669468633444872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.252089095327638, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.479587420290324, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7929793091980948, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17729342349788402, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.244763569041607, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.643564802750769, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5354507047330319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7207116589629536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.37022544715902417, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0649964477979417, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6335601159135201, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.034094489186527, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7692282100551617, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4958713181084539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.504992476594659, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3029811432224535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.29602771849462073, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.669468633444872, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.780583475855092, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11962910826688716, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11271789827058198, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.29009216024568696, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3029811432224535, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5354507047330319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9955519761486223, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2415448760697902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.479067465269716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3291982785936147, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5553693991039403, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4013857821177897, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.5317961130311244, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6163453162784169, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -3.808929643083874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -4.41438155658807, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9727007904832199, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5321249227367075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4958713181084539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0132377729860427, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -3.0828290327656482, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6589739711965588, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5354507047330319, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9431553138257205, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09438137031046012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1909305322793546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1115187558653617, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2654244385007105, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.40387707362421565, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7241012809792846, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.358035921012501, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3091902401057345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11826479696244824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.687949910533536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5836930852230418, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3492482908993013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5623071028203454, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5556823109799676, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20890015629022507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.24376110777364945, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.013654377400781, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3740106780171186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9845399101339594, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3038434868740227, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3407938872776515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5374768636407405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5127558213279064, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0556638461525996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.2811378101772888, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24479783249137757, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6011721984801873, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.867352473373618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6771582565023857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.945648039314887, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.6297261541644317, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.49763695878798697, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.720786484647653, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7528438700040851, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.11826479696244824, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.687949910533536, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.36139152568450505, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0751293559283726, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3492482908993013, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7685912592903799, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.48340371406601035, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5497612312675891, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3253640277102856, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3091902401057345, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.013654377400781, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5374768636407405, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7501505306651377, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8101063531638153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17445325777573406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.953688372334771, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2000041458445758, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7516067021985954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20890015629022507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5289178620566084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3407938872776515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37011422514209014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7501505306651377, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8195511522379069, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05659748416390968, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9093668297329842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7046049300635325, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5275514218759121, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5232596275808988, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.02986232282956651, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.27387159873334177, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.9511765757498014, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7501505306651377, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9770963864124804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17445325777573406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1851386204426582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7516067021985954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20890015629022507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.782783979035691, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1016653375194645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3407938872776515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5384533585671843, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1803243210764214, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1809537208480765, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17445325777573406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1851386204426582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7516067021985954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20890015629022507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0179406117989809, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.890894779821516, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7183312428188044, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3407938872776515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8252915318721608, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9770963864124804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17445325777573406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4612982899893106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.516406815561596, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20890015629022507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.520911895382626, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5843673891328216, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.760735664841699, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.931846403157182, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.17445325777573406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1851386204426582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.1270053947992227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7516067021985954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20890015629022507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.49732013494319094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3407938872776515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8589519394771723, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7501505306651377, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9770963864124804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3929459296542779, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4152561976888318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4572117182615387, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7516067021985954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.20890015629022507, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7993131229984578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3407938872776515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.540201584876751, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4093207321129477, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5645864487565413, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.9770963864124804, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8568599694136317, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1851386204426582, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7516067021985954, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2566245009558241, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.0648929356320179, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.21189158555878862, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3407938872776515, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.061022567895053115, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7501505306651377, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0888288014824099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9994929385060449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.510475692857389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1352941703430883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6006650146834759, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3994728298111989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 4.3931063729076385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04315165330575371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3775251219066487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5733437998128263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8736822149188708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1788847809473624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4450273911428497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3289162717997631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7822774960097094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7656377809688033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08019140514225653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.636066738502061, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8647979018305822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6740922130049984, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0888288014824099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6761861801263827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5718670908900075, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.642225524637566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.1995113394944219, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0422293721770433, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.326400213609103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4371318728887248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3775251219066487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5733437998128263, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.0136962272974588, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1788847809473624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8075430983423377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3289162717997631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7822774960097094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7656377809688033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08019140514225653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 7.432431270030143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8647979018305822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.028180198160363, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0888288014824099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7908543840472964, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.510475692857389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1352941703430883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02690317986010802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3994728298111989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 3.326400213609103, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4371318728887248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2185754091767276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.348294510378778, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8736822149188708, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1788847809473624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4450273911428497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3289162717997631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7822774960097094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.6945655471845347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08019140514225653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.613394390959883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.031124610659137852, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6740922130049984, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0888288014824099, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0553540842966265, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.510475692857389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.1352941703430883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.02690317986010802, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3994728298111989, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.844209491816797, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4371318728887248, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3775251219066487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.782120204111572, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.440071722208262, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3469656405149015, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.4450273911428497, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3289162717997631, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.7822774960097094, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7656377809688033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08019140514225653, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 6.613394390959883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8647979018305822, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.43297770543170333, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6476083018170362, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9503950764645901, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7609722758014021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5953596920916915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.034906491840888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.503142278526748, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6514734954293905, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.216730053329597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6637430545731362, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7589356649578891, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0094394424847075, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.19817054130752296, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.113125790683248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.42269563981501657, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5463557497205568, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.38110862641202115, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3299240565029071, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6889823406348137, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5081116103092463, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7609722758014021, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24163275810479018, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -4.034906491840888, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.5565062665632516, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.843966475633992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.216730053329597, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2543143051442516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.000181099875652, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.905151823792597, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13213452302935205, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.119462423949712, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.8193493242008474, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0037496215769353, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1217953354126626, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 5.622009296605404, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8477087626127509, enabled: true}
species:
  - id: 54
    best_fitness: 10
    last_improved: 70
    created: 49
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908]
    representative:
      id: 9806
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.9005790948412915, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2951797913697716, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 4.826786769981769, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.758364224674025, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7706436434441082, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.2381349828060193, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.25032478577801787, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.011298340496639067, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.7236923554842776, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.0199466657686391, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.62105191971892, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.8399284673795142, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.59380832942157, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6531564075245497, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.1223726809622914, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.611695565417257, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.1744752665130738, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 5.374926246934983, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.4039155071084584, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.0808173479875416, enabled: true}
  - id: 79
    best_fitness: 10
    last_improved: 86
    created: 69
    members: [9909, 9910, 9911, 9912, 9913, 9914]
    representative:
      id: 9812
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3482939129982388, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.06217464576516557, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.288531167001685, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.473682706916022, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.42408460990589736, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.10666502599579586, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.5117705602286651, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.009292142152896, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3519035163076816, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.015022883776763973, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.5901709123899348, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.3580544180538947, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.6795840174345981, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.273150419705315, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.3946573339993638, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8490363509359053, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.2297360909218278, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.5954306806505978, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.23161114462777999, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4073452073795481, enabled: true}
  - id: 83
    best_fitness: 10
    last_improved: 86
    created: 71
    members: [9915, 9916, 9917, 9918, 9919, 9920, 9921]
    representative:
      id: 9820
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0587499594939507, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9770963864124804, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.8881844292066237, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2860117612532773, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.1367457629436277, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.4260257513199757, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.254722148478821, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.3086173191470805, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.0507419389153516, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.0063218798047058, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.017686144646544, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6711851072926787, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.4875301664526024, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.8451231302994453, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.6457758651153729, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3570085110220158, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.3020627334339836, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.11394861440248738, enabled: true}
  - id: 96
    best_fitness: 10
    last_improved: 89
    created: 80
    members: [9922, 9923, 9924, 9925, 9926, 9927]
    representative:
      id: 9829
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3621169615091163, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1752488900507174, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.4394277445109123, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1497478674239079, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.8506487470817794, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.3133936755522289, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.8018965518157593, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.8458177291733574, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1718074467796732, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.6421865574113328, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.458527894744055, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.2285966961843937, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.62983414522886, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2414654311029154, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.365508834384845, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.3513562517862207, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.6735788220635459, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.723592883373948, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.9433769233770284, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.27444332160656404, enabled: true}
  - id: 97
    best_fitness: 10
    last_improved: 98
    created: 81
    members: [9928, 9930, 9931, 9934, 9935, 9936, 9998, 9999]
    representative:
      id: 9893
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.25763566863241083, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.7350199557564734, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.527136887807279, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.17173557527688033, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.2758467053511, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.028347813136886, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -2.0869423716636213, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.0385411296623324, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.000181099875652, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.905151823792597, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.09481562688401168, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.08318094306857751, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.8193493242008474, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.41006458952189995, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3500355682757035, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.644783971572054, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.30917106948467654, enabled: true}
  - id: 98
    best_fitness: 10
    last_improved: 97
    created: 81
    members: [9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945]
    representative:
      id: 9844
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.027385001283959, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.332111377385309, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.4132519693459495, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5589247172003486, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.9255387019742322, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.1812287882142742, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.574904565296389, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.5018418206270778, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5135178679710494, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.1493276327040214, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.4990102672417135, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.26660187698536464, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.3774565941189865, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.644317445594637, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2577334309435516, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.44692079603484114, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.4883582061683964, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8244472499823183, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.016581216384195074, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6943818178785157, enabled: true}
  - id: 99
    best_fitness: 10
    last_improved: 92
    created: 82
    members: [9946, 9947, 9948, 9949, 9950]
    representative:
      id: 9852
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8142157446361062, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1187900413027285, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8942412236378328, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5907641648479374, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.0930363281594513, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.8656034596675466, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 2.3071608173605425, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.8376989382575142, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.8002168096287288, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.4058488447876865, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.4765293020534807, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1058571066166807, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.808064739554536, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.6874110478909117, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.167093484082257, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5667850201700654, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.3175735313708649, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 5.9647133151713385, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -2.653599738793524, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.20516146893975204, enabled: true}
  - id: 104
    best_fitness: 10
    last_improved: 90
    created: 87
    members: [9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961]
    representative:
      id: 9854
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.2647973741543987, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.5020628825108318, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.9107357301663548, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.15330563886432158, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.5120640097577088, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.63361326986041, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.108680961431275, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4346405599164622, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5276429854282005, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8783542818586776, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.13790882724351738, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.05106997916397825, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 2.328446121808356, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.10122514459321, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.353382707642105, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.646692170023302, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5794050610247816, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.1384959704059472, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 3.2978987271339237, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.5164382943969725, enabled: true}
  - id: 105
    best_fitness: 9.240334992499134
    last_improved: 95
    created: 88
    members: [9962, 9963, 9964, 9965, 9966, 9967]
    representative:
      id: 9862
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.615432849592462, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.64462281303791, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.2374658760368784, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.4663227323651693, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.312927253407495, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5030266278638251, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.10469363674695045, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.8306490162460527, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8256567093246057, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 3.9081223778483722, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.9659953605267986, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7018036842873724, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.02022870155547, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.308197535696531, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.7689807678072089, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 2.2368956677607756, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.5069494515299195, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.05793161105938624, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.23347237131650034, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1441495052818216, enabled: true}
  - id: 106
    best_fitness: 9.973984274400488
    last_improved: 98
    created: 89
    members: [9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981]
    representative:
      id: 9867
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.0659426227115505, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.1257522132327393, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.642553392703358, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.4375745460620982, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -3.806941752503663, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -3.485285283278311, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6864731832352396, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.649098407866552, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4958713181084539, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4927517358782041, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.1825196906822748, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -3.2500277864940865, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3604636628216829, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.5354507047330319, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.539904397368016, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.2063218361448818, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.7174003644303542, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.459996049676327, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.48181421956075554, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.02703087857860037, enabled: true}
  - id: 108
    best_fitness: 9.304427610898184
    last_improved: 96
    created: 90
    members: [9982, 9984]
    representative:
      id: 9871
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1422880167785947, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5461319717790217, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.6979922446132374, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.18083074853983805, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.6150376705320721, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.26036961804071607, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0587374127466358, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2528196215644285, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.1380592154982994, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.0719591402163176, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.44985762015427955, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.8959729300720456, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.9229406875687132, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0053744958183883, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.45885529339451336, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.02290428855925908, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2861986764911191, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9210664785062003, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8129575164832886, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.15969447077375243, enabled: true}
  - id: 109
    best_fitness: 8.669371113767381
    last_improved: 97
    created: 95
    members: [9983, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993]
    representative:
      id: 9879
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8728581403648072, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.9770963864124804, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.17445325777573406, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1851386204426582, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8382709196586544, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7516067021985954, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.20890015629022507, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4357093513750522, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.10718871679964612, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.6539722846135785, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.12024471149835703, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.932887539994019, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.0837988850731946, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8846002638618076, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.6268664530916042, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.3407938872776515, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.609687084275365, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.1513086488586314, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.8147866133784833, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.7501505306651377, enabled: true}
  - id: 111
    best_fitness: 3.4190091737761925
    last_improved: 96
    created: 95
    members: [9994, 9995, 9996, 9997]
    representative:
      id: 9882
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.0888288014824099, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6761861801263827, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.510475692857389, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.1352941703430883, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.02690317986010802, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3994728298111989, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 3.326400213609103, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4371318728887248, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3775251219066487, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5733437998128263, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8736822149188708, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.1788847809473624, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.4450273911428497, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3289162717997631, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.7822774960097094, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.7656377809688033, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.08019140514225653, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 6.613394390959883, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8647979018305822, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6740922130049984, enabled: true}
  - id: 116
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9929, 9932, 9933]
    representative:
      id: 9929
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.7086586236713717, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.0977093220555245, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.3769245079277126, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.18793375055852618, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -4.4209112534766675, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -2.897511811383803, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.140179554787501, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.514212840386643, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.7141519046448803, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.9961116428336498, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.5731075049594905, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8154739780032065, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9712246403536053, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4087104126422076, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.211930060061318, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.5898896127742759, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.0433494323196868, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.5896763562182756, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 5.917179695527406, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.1019578310722349, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 350
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.910933765041497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6490966659104778, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8494488872887944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3545192567076528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.2208895130857385, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9045004123713833, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6477506716728274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9230355364291258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6135647414761518, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.616667501772661, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8927648175116294, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6816185285682046, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9345125287548075, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5569567799143245, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8060551337866324, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5507819215121417, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37624025726106014, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0076580308881557535, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.24442203661709794, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9806958416131994, enabled: true}
history:
  - [0, 4.754654110069066, 0.07880382941683232, 0.5059247707670532, 0, 81, 3, 6, 20, 0]
  - [1, 4.754654110069066, 0.17345738422500862, 0.682145346599002, 0, 100, 6, 6, 20, 0]
  - [2, 9.846731364303048, 0.6884892476448191, 1.9179138055881024, 0, 227, 8, 6, 20, 0]
  - [3, 10, 1.3121557052019939, 2.2179996795462724, 0, 350, 8, 6, 20, 0]
  - [4, 10, 1.6662990532293274, 2.472145372993848, 0, 451, 6, 6, 20, 0]
  - [5, 10, 2.4210792989697394, 2.948929744246788, 0, 500, 6, 6, 20, 0]
  - [6, 10, 2.957441081091762, 3.103336032926213, 0, 600, 8, 6, 20, 0]
  - [7, 10, 3.129622306243824, 3.3340767434579157, 0, 700, 6, 6, 20, 0]
  - [8, 10, 3.0688075236185735, 3.414823318395653, 0, 800, 7, 6, 20, 0]
  - [9, 10, 3.4983688272628655, 3.632938086254212, 0, 900, 7, 6, 20, 0]
  - [10, 10, 2.8545374080273933, 3.00584783009771, 0, 1000, 6, 6, 20, 0]
  - [11, 10, 3.2349428989646625, 3.355006016809406, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 2.6315193701022963, 3.120622224669495, 0, 1200, 7, 6, 20, 0]
  - [13, 10, 2.801230215193493, 3.3328408608426683, 0, 1300, 8, 6, 20, 0]
  - [14, 10, 3.050001662076543, 3.055276979349094, 0, 1400, 9, 6, 20, 0]
  - [15, 10, 2.7604219773337184, 2.9039571022264, 0, 1500, 8, 6, 20, 0]
  - [16, 10, 2.46501442939411, 2.952900235141214, 0, 1600, 6, 6, 20, 0]
  - [17, 10, 3.047460828954256, 3.3870410706920384, 0, 1729, 8, 6, 20, 0]
  - [18, 10, 2.8805532715547133, 3.2801938909904713, 0, 1827, 7, 6, 20, 0]
  - [19, 10, 3.0895407211176926, 3.100570124064105, 0, 1920, 9, 6, 20, 0]
  - [20, 10, 2.9061725239873244, 3.2644138257290285, 0, 2020, 8, 6, 20, 0]
  - [21, 10, 2.628411026395608, 2.9147285819446576, 0, 2110, 7, 6, 20, 0]
  - [22, 10, 2.643654669448971, 3.02314497177874, 0, 2216, 6, 6, 20, 0]
  - [23, 10, 3.1979515644437386, 3.1576394466381354, 0, 2314, 7, 6, 20, 0]
  - [24, 10, 2.8423354773179184, 2.9911927256163247, 0, 2411, 7, 6, 20, 0]
  - [25, 10, 2.3968955775363923, 2.952080970014558, 0, 2515, 8, 6, 20, 0]
  - [26, 10, 3.08878378990351, 3.296271269720191, 0, 2635, 8, 6, 20, 0]
  - [27, 10, 2.9907416060234926, 3.4788738745774626, 0, 2725, 7, 6, 20, 0]
  - [28, 10, 2.6086269129729898, 3.218154512697189, 0, 2817, 6, 6, 20, 0]
  - [29, 10, 2.5888041042967593, 3.1660785309528476, 0, 2913, 9, 6, 20, 0]
  - [30, 10, 2.9630539158039646, 3.0563840919493765, 0, 3007, 8, 6, 20, 0]
  - [31, 10, 3.027520985334972, 3.171862809875339, 0, 3112, 9, 6, 20, 0]
  - [32, 10, 3.422698027489543, 3.334946372626881, 0, 3212, 8, 6, 20, 0]
  - [33, 10, 2.4743766833747576, 3.1116387152033367, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 2.0427060443384493, 2.683993761832816, 0, 3400, 7, 6, 20, 0]
  - [35, 10, 1.9820533049926428, 2.7422748724098183, 0, 3504, 6, 6, 20, 0]
  - [36, 10, 2.078665902686252, 2.735767390493706, 0, 3600, 7, 6, 20, 0]
  - [37, 10, 2.2928623692342343, 2.925034365123458, 0, 3700, 7, 6, 20, 0]
  - [38, 10, 2.4124884422201465, 2.952382901242134, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 2.2285174325938333, 3.146777916114755, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 2.2636401421806513, 3.048998488041044, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 2.2760192311982577, 2.929535146971189, 0, 4100, 7, 6, 20, 0]
  - [42, 10, 2.797832928061017, 2.878746730115196, 0, 4200, 6, 6, 20, 0]
  - [43, 10, 2.224610761054832, 2.900752627143888, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 2.4824278855293453, 3.157756054585361, 0, 4400, 4, 6, 20, 0]
  - [45, 10, 2.131497992237933, 2.848954306242304, 0, 4500, 7, 6, 20, 0]
  - [46, 10, 2.5783744936434, 2.8920957404220426, 0, 4600, 8, 6, 20, 0]
  - [47, 10, 2.7239621679425943, 2.942648775679847, 0, 4700, 6, 6, 20, 0]
  - [48, 10, 2.5047685868381873, 2.919227346899216, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 2.148252718920887, 2.913487320335516, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 3.0163528768340857, 3.1159862147545274, 0, 5000, 8, 6, 20, 0]
  - [51, 10, 2.7975081253912024, 3.1322260958355774, 0, 5100, 8, 6, 20, 0]
  - [52, 10, 2.9673547922587447, 3.5444597649193335, 0, 5200, 10, 6, 20, 0]
  - [53, 10, 3.06390236182075, 3.415437264254522, 0, 5300, 9, 6, 20, 0]
  - [54, 10, 2.3501025522361694, 3.0332474825449682, 0, 5400, 9, 6, 20, 0]
  - [55, 10, 2.80511709090205, 3.1793485658317757, 0, 5500, 9, 6, 20, 0]
  - [56, 10, 3.0993462646203227, 3.3464549306566838, 0, 5600, 11, 6, 20, 0]
  - [57, 10, 2.7446715502198606, 3.3641930632965495, 0, 5700, 13, 6, 20, 0]
  - [58, 10, 2.613839873062363, 3.1413337595688122, 0, 5800, 13, 6, 20, 0]
  - [59, 10, 2.5938619255074924, 3.2150412706900693, 0, 5908, 12, 6, 20, 0]
  - [60, 10, 2.6458258489314983, 3.022068997855847, 0, 6000, 12, 6, 20, 0]
  - [61, 10, 2.90682893682947, 3.1782121781889288, 0, 6100, 11, 6, 20, 0]
  - [62, 10, 3.080905987708565, 3.177211963040603, 0, 6200, 12, 6, 20, 0]
  - [63, 10, 2.8517538639604836, 3.2345185540249872, 0, 6300, 12, 6, 20, 0]
  - [64, 10, 2.7276211125397585, 2.9625602960447077, 0, 6400, 11, 6, 20, 0]
  - [65, 10, 2.921489888383322, 3.230936960210621, 0, 6500, 12, 6, 20, 0]
  - [66, 10, 2.9095779868620344, 3.122001470161012, 0, 6600, 13, 6, 20.01, 0.01]
  - [67, 10, 3.4767069580288386, 3.4109163003996534, 0, 6700, 11, 6, 20, 0.02]
  - [68, 10, 2.7976102523209083, 3.154807860823888, 0, 6800, 13, 6, 19.95, 0.05]
  - [69, 10, 2.591827773385225, 3.1156324897202405, 0, 6900, 15, 6, 19.97, 0]
  - [70, 10, 3.0566784388120385, 3.1630900084604683, 0, 7000, 14, 6, 19.95, 0]
  - [71, 10, 3.225026602250462, 3.3194045256884896, 0, 7100, 13, 6, 19.92, 0]
  - [72, 10, 2.6719049621532975, 2.9304078279473034, 0, 7200, 14, 6, 19.9, 0]
  - [73, 10, 2.83035993780635, 3.0120690401784938, 0, 7300, 12, 6, 19.98, 0]
  - [74, 10, 3.224027202493186, 3.302800086300093, 0, 7400, 13, 6, 20, 0]
  - [75, 10, 3.022060981211465, 3.292664845311664, 0, 7500, 13, 6, 20, 0]
  - [76, 10, 3.342636044569372, 3.235359441744411, 0, 7600, 15, 6, 20, 0]
  - [77, 10, 3.161981115903298, 3.4483381367674473, 0, 7700, 15, 6, 20, 0]
  - [78, 10, 3.3486797778440156, 3.645051618697234, 0, 7800, 14, 6, 20, 0]
  - [79, 10, 3.70438809167956, 3.528530616554302, 0, 7915, 12, 6, 20, 0]
  - [80, 10, 2.93354237599933, 3.3160218034555586, 0, 8000, 12, 6, 20, 0]
  - [81, 10, 3.36707755809855, 3.424465153126869, 0, 8100, 14, 6, 20, 0]
  - [82, 10, 3.152541487152841, 3.4023311986788336, 0, 8200, 15, 6, 20, 0]
  - [83, 10, 2.147825038578637, 2.720346058229217, 0, 8308, 15, 6, 20, 0]
  - [84, 10, 2.9063456919865263, 2.892231388915334, 0, 8400, 12, 6, 20.01, 0.01]
  - [85, 10, 2.8971218540238253, 3.1635778358712723, 0, 8500, 14, 6, 20, 0]
  - [86, 10, 2.9292464507784963, 3.0614992479975527, 0, 8600, 10, 6, 20, 0]
  - [87, 10, 2.4797370550653786, 3.222020464693995, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 3.329675133525051, 3.622345108408494, 0, 8800, 11, 6, 20, 0]
  - [89, 10, 3.5290746211847313, 3.7098514241084164, 0, 8900, 12, 6, 20, 0]
  - [90, 10, 3.569479770777681, 3.5693684840232622, 0, 9000, 14, 6, 20, 0]
  - [91, 10, 3.4195425997104145, 3.591223523454765, 0, 9100, 13, 6, 20, 0]
  - [92, 10, 3.6755700818978827, 3.619162841870065, 0, 9200, 13, 6, 20, 0]
  - [93, 10, 3.6393260577899973, 3.7037947834186498, 0, 9300, 12, 6, 20, 0]
  - [94, 10, 3.8310152066015233, 3.36825233492003, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 3.476853065379436, 3.58944193723297, 0, 9500, 14, 6, 20, 0]
  - [96, 10, 3.3427715776597684, 3.277925152673285, 0, 9600, 13, 6, 20, 0]
  - [97, 10, 3.5697901875695637, 3.702435471445343, 0, 9700, 17, 6, 20, 0]
  - [98, 10, 3.6884873129485323, 3.6561608928550346, 0, 9800, 14, 6, 20, 0]
# checksum fnv1a64 13bc46f5ae74dafd
