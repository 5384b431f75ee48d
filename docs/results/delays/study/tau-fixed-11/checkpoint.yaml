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

rng: 443718280119285608 4877024971156287548 12640280568203614750 5017914106090019171 17698709443951382133 3392073843628785747 13336844558251764370 16564890183485400530 8975766313192645152 12311452984586806154 2016433109260088883 10338836043548649553 13179205596862018594 3355795900645615427 7358114111423658369 13062940597247988416 17022275386025562987 1892923166885826245 17168673887495996320 13983271801927606377 15383692931856365320 6223388734317148900 3229383282495458815 9589965509233423375 1876338914943602690 1710961805972265855 10965054315389371587 2106947729864813305 11017715952378900343 10652539375428358348 12179997474392436557 14983909946374979998 17173558042958238315 9071539969529371706 5889052806091244466 3149407318373782934 7872067298261208984 6243719013570060946 9592669939635273406 6214961692433331405 5434118026052461580 8068494804236941824 3420548251071464646 1659572822944340247 6456220265777324817 404607066398621943 3591998696271426816 14756986706013949284 2435786483975238676 16848168793539915759 8962904019071636552 16788552749726990451 10607414408797207514 9225315454618390579 3896358013341773342 11475460223262093367 15041505129151120550 10694772275621132883 11127738661292479261 9343205508984685154 2650016694854528841 12250562783226036901 1545694650340443287 12095031683830583286 10490649263329484554 1440396581908908753 6314446287828596536 11139574167418468778 430914353591367707 2550964169325143302 7571626455579358192 17648774112747131088 12400039123964483704 7426742275859303193 15220580477994623447 16178182117852834250 9344306046219655812 9698222080381874958 9594207705666374535 11839775613342338611 16356190106565377975 17866799948938199634 16887486871089197472 2646599126546525335 3564725095154717777 3275788259381282726 16083313136623690320 10557384694304176151 11199862319523938266 9449256177581293492 17066658868959518281 8780366042994652619 13865393583770998040 15878556187592117038 15873593399739912849 17726709995389823244 1664256894636818733 17643064098788779098 5045764831334942125 5562120746414004342 16166753799157266596 15403367998494290153 14237627467528919129 16594247616942794000 11001385209778118606 13546001588740455516 15985126155621718996 18042335180473391361 15932838929360972977 13694343637154596105 15988203731476391323 13803981770477915862 18399242311063049148 8308369802943058021 12312887885896271334 2445472652085989662 17273020657068283936 12419547270132578052 9192841318034419252 10170782535343600583 10164827918645184084 2648487403157164269 9175747396777175410 4198751782746434867 17300533809051887966 7462728722890602686 16039248888092556598 16405767683999185007 13069931644574942357 16226271752676019045 4987142280038580441 8911531846297930347 17063046064784398510 16195082163370391242 6221451379825977130 13526288263438877691 13582337524079955083 800125530005657106 5642402892879442734 14266246477361580076 420043305845044852 2834099211541073630 11087524487532269625 1872322893230177940 15247430157773182129 8590146270266928396 16895151608291823855 16442731151295410029 2907518651384028316 17768636109830465589 8972698482433889068 4672667513712886191 16530716291178221031 5634425115254330506 13405728291871685132 901146017126334147 13309374363071888254 7367565845602621110 9728078637919026786 12903850782455782563 14881757192703727404 7968656046610543915 9522337024618170885 14572421690707488577 14756704363984278747 12625535242156053514 9730362797177813917 16334610465412260233 15453847538524008944 9884025491961551783 6656707532376373762 9742473798018151402 7668385883628857516 15165914894927235594 7101036505617142697 9418238694266768720 14381912611969646219 7091049355429659418 17936681212950935108 15353347891481013944 4071082156330246602 7210234288015684038 10364110560158951218 15005499633602591731 1911301432840348528 16520443549135140417 8775473547462632084 9210255603400432711 2416658335459495654 4121860376861488552 9618427977759103014 4499525571896099648 15570543779452797539 11684512650199055186 13380365288394509669 17991413657013761515 4733119434721450619 18182205779254823134 232697661697376827 3522062541056104225 4423163795589595497 3353618205273428904 4031305048765822900 18007022075825488606 7614122470441583081 14794570545847181600 15328789672919674203 9929501517750043800 13015719672910701248 9004153556987349601 14583112372960837335 17057412564697638850 11580596604099604584 16663586645472874853 15279039023135355451 926590134202317942 14929879842080511858 2690306200478972501 10447304398500554345 1919193325497097132 16165164701971877175 3279931477243735456 12142587662909138573 7385646617811248284 14261298224157766026 10529856362260631007 3261574746809557026 4402170322599164997 14187383898385421417 783106943205022204 12709522596113382162 8529875903195813672 16432448819900843401 11135581680828428812 15640455160808586051 1005753926497739404 16031620250436038168 470897695353095254 12218520230767047227 10296939581218936119 11767373006767297857 11709972942661186252 17162829596276986975 14756510325294330279 13172756686066793320 6530655218231131747 16234075426455291121 18116019723480878450 10522445784225792985 14179615624238244654 7659169831694820714 17296792995693991356 18182093093996904637 9088390324219426593 4184933330789339659 175774906456763162 7537492649961235990 22258981105250917 4216018747562819387 15156130537578831387 8575209760007599604 13351805204603295885 4194560341558200886 16821691776672396813 12985319074544167776 11436200624428045856 13735270100275836951 9898888269613239652 9015822425247757663 15567359319682293297 4735346363117354386 1900978055891896349 15153589212969520487 6314012090254867544 16160225448930791790 5102423679818223724 16224448549291478617 14956207509826990498 9781553765553851203 6583833119949711087 6448525371585627036 14179766106490611734 9974956197323227402 8746391107184744995 14170029273229191416 14490232389075391029 15058290425475111599 1572316440866267478 17130936653087993972 17993293536223195124 13771751952374527356 17826777404996440798 6530132672480484262 16472545304552954849 5007009506040820572 3141975855780378011 3120861244880677439 317019704966997683 832779831160129132 672202770934930994 15796562560731737083 16036555011939735537 9527728535971272028 1201569971299155783 14424442241091389646 11626297303464091247 263480007276703531 4034275177893990340 12250806763368263468 3348983451702642371 13944608611558098734 7524098092606358903 277
next_genome_id: 10100
next_species_id: 136
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 10, 22], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 11, 24], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 5, 21], [10, 7, 23], [11, 5, 25], [12, 8, 27]]
  splits: [[0, 7, 10], [0, 8, 12], [1, 5, 11], [2, 5, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5080560171471431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.626810604353449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09945590636311881, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20737739688851375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.961854785199275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34467031536660964, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8610422043832754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4441158716246107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.23669955185360636, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2151462204152194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1376286868222501, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.452088649872887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4386000020324094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7618124697066591, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3561798412382262, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4895951552395764, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.037956223162419, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7094280142510774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5775422994069462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06777540566788276, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007390733113655679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.383663177812508, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.021645280672559775, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1395516993690036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3199110939803771, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9121026232275129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.07101901093875385, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.018913379782189543, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.870762207735001, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.23467161031816308, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5080560171471431, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4669388244515673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769982892037167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.18913098598963604, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5006151393307563, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34194063537588093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5942677422185274, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.28304649502038576, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.692707933013088, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4541120332616192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.1304996234476294, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5441904553345698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3212547020781745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.350757074594631, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3561798412382262, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.10376913507675245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.256598494191924, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0576331030945594, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6196929478857265, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44788178237868087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3015422060234798, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5694300075717317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5379191552167382, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4284553861672169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0021884639200703826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47178342959179514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.337170905272767, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3212547020781745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2457509325387275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09226113036424277, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.12945997056358438, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0296228229749613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9128684182824642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.039926455769567826, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0135643572644868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4284553861672169, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15422478180829682, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.840647025601927, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47178342959179514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.102928572406473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6915048740564906, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6043508331248271, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7412852682196716, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2457509325387275, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2788582936804243, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23084600754804147, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.4669388244515673, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0554459783546553, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769982892037167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.44788178237868087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5694300075717317, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0135643572644868, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.038660615814273214, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0021884639200703826, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.47178342959179514, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.102928572406473, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5837728101470743, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1508238746586688, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.5441904553345698, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3212547020781745, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6432317168634933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.680424546649542, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.03278313682370321, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.626810604353449, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9349599207201837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.20737739688851375, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.961854785199275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5882220696649011, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5775422994069462, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8610422043832754, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4441158716246107, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6515086830735224, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3160779141360575, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2151462204152194, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9121026232275129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.452088649872887, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4386000020324094, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7893184517050427, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.210783608828034, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9769982892037167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5167000591392386, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7866384933516499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34194063537588093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6140304256701564, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007390733113655679, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4541120332616192, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6463122999924413, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7508448661644456, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9121026232275129, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.24761367909339416, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.09872955730966454, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.7893184517050427, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18150972602043058, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8525231645870384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5210300255590815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1029364948943043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.833907223174294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0285669915004299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8456469574156027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42318353699231204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8933185262687144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7355310347045165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8555922566777322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7110754047454553, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6193656731974977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08774740074197676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3213283006298434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.048511416344332633, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3251687367505856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.009701368496306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23573848711414325, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7462179847327222, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47066754739845124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.584494862897147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5992768750169435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35305518456106566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.24889705980490728, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.506201987053918, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2440954307170191, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0015945837884858705, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7700946421948993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2530919315489372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.771368386896336, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1991173116041916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47066754739845124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5702916625325425, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.42469707561239356, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08774740074197676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6726600752853562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.73875556517089, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2440954307170191, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18680016319784962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7235386423114205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.009701368496306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8925870214091731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3741790595113836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4455911747363466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5441557065463951, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5281107821647346, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5210300255590815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1029364948943043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.833907223174294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3251687367505856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.009701368496306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.049451870307043, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2552788152718276, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5187052007864397, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2315659967359158, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5050152869456666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.042184405038616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1378560814076644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.672220037607388, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5568865374139205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3620233424613195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.4189655325771513, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5693960525125057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2283182892201692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3380706686466382, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6489937257439498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3954420463134825, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7995699095000788, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5923448225519614, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3452528419009457, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6193656731974977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3866889710308488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.222618875088665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18136206245180536, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7382401554923415, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3166101082702081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7207059977351984, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.009701368496306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3741790595113836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8525231645870384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5274891725077913, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1029364948943043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.1360785546662235, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8379703218516603, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8456469574156027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42318353699231204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2902502527762865, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8525231645870384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49197529466104717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9637075771393676, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6193656731974977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1029364948943043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.833907223174294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3719142776746043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0373328930874193, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.0045916001975723, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.093010042703873, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.0266389796782665, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3741790595113836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.4702227656400201, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.584494862897147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1553832690478432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35305518456106566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1646075025148308, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.37507621327024154, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7700946421948993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.612027680459061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5042214942446039, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.17872486686523237, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.148524352964034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1991173116041916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6982483957819117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1378560814076644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.016883366393926624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.5125577317360626, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3895697320457696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5935691006287247, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3719142776746043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.686382544120313, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2283182892201692, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8925870214091731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.8569732893114743, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.42427334592111354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.584494862897147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5992768750169435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.35305518456106566, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3085725856914652, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.35361720325351104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7377852864093108, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3251687367505856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8925870214091731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.148524352964034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8525231645870384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49197529466104717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5210300255590815, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.328812502155147, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.833907223174294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3719142776746043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.3251687367505856, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.009701368496306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8925870214091731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42318353699231204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8933185262687144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03878380766845124, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2555432748973178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.16386764789981, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03940503534581777, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3823189522335744, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9664812550549648, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9717756805735172, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.691755895035231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.47303000277730267, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3832862840173408, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3213283006298434, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2532779119331793, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.582603225232241, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8925870214091731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.9142522457219582, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8569897172177093, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6982483957819117, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4506224799376435, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5136801323520621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7948579118754739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.833907223174294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3719142776746043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0285669915004299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6576732505300334, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8925870214091731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5076589113001928, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47066754739845124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5942251354551684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0672035958600152, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36824632405258884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9850532470386859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6726600752853562, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.0659422497673274, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2440954307170191, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18680016319784962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7235386423114205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2530919315489372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4455911747363466, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.49197529466104717, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.175779883400827, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.18038580957605624, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08774740074197676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.31690047420472567, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2907549605848679, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3719142776746043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7700946421948993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.612027680459061, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.185319955154229, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1580941888186953, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.009701368496306, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.148524352964034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1991173116041916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8525231645870384, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7381120320808829, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.945293244392147, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5236608512651715, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4817769933623184, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.833907223174294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8119920658051585, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0285669915004299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8456469574156027, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.42318353699231204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8933185262687144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.18211177562973366, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.47790626324587093, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.063631035038649, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5136801323520621, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14907096766868055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.433538775123955, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19070633257057268, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3719142776746043, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8925870214091731, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2555432748973178, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.416836220923326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8555922566777322, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.006408276541409, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7334411233520148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7839495322330611, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.8357660966938414, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.222618875088665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.18680016319784962, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2298064428669497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.14886232973704022, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9620850769305722, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.582603225232241, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8933185262687144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7518236685584732, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6375699342402767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.4564295667740144, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6193656731974977, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.35361720325351104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7700946421948993, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.185319955154229, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.1655323452834594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.201836639961048, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.148524352964034, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1991173116041916, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4759980657899585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9400270198736835, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4166973782049467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5050152869456666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.042184405038616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1378560814076644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.016883366393926624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.359748870262556, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3895697320457696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.535888509883619, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5693960525125057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.7449711686720542, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6489937257439498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7921712788157055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.47066754739845124, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7866646012607539, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9098863821789978, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9850532470386859, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.833907223174294, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2530919315489372, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.777390872666018, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.866796407507119, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3575185668273708, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8933185262687144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.217290025989192, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.46859970446396476, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.160192321991861, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.042184405038616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0833765864086844, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.016883366393926624, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.43014117887075654, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -4.086759883480033, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.15374084636707008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.137192827584933, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03700638483250007, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.185319955154229, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3247162527759832, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6489937257439498, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7921712788157055, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5711772950788101, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.18861345445351008, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5050152869456666, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.042184405038616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1378560814076644, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.1029364948943043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9437072679998666, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3895697320457696, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.246431448085818, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5693960525125057, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0285669915004299, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.584959174257733, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.06644980755096369, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6815919759748799, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8933185262687144, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0527376929574461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7348742676252258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5004981547412007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5545733502117254, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0780764758767889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0613899303387693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.724451410894684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.52122065665181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4635418562524167, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.373264502140539, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6429687116929714, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6065480123488405, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3062276845303118, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3024166131174593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3132577100659142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14614442711193198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8304711774223736, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7198502773110151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6658008452119968, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5540856610879735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7491289555861356, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7431131643997504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7822117424528254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2730905450311005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8276353616853735, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9271339408149515, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6287836460640641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.41559336468978225, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.174181331994049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8735882616207539, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.14436218919758928, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9814749375606426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0203862687025422, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7176865862578715, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8120741850451363, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.798941125535744, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7906863386537581, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40841122420544484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1847795121717104, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8458742640681933, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7715200230133604, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03516783517265776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9397693589498519, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0527376929574461, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7348742676252258, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5004981547412007, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.45240917471526676, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6589457662144291, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.547483443204978, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1668989345263984, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.724451410894684, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6605559022472813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.787211373727356, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6987007437051049, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.113500317612343, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.548542076467587, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7285803267984058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1715960794952511, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1759779481375316, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0780764758767889, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4115548384208343, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3057962388258494, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4162119829970141, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.09109798027064969, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.920930834199687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1968893507863503, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0851380666325594, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2997616201270638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5540856610879735, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.118584771389743, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3457279523885128, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.732792854208028, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7822117424528254, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9536052133519459, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1523135119226375, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3024166131174593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6665602127769941, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.19907036867485, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2586782814194433, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23834321056971303, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.174181331994049, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7971076941130925, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.32556242868782787, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7285803267984058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6852265447909708, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5754357078358779, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8484345749556425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.270699203082615, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7760189378288029, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.745098400406009, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8407956079041302, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.40841122420544484, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4115548384208343, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7171229475861605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.810324602697218, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.920930834199687, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.679340351135051, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7285803267984058, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0803439727724633, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7352395101114323, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6490159755472518, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6270387055552176, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.26864522898915055, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3024166131174593, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3132577100659142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14614442711193198, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.7774267612654704, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1461146504128779, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8119887982849467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3416022339803924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1543261539689833, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.26398308530254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6549511370638754, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1818253168286663, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5764191910772576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7455428684891681, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.04553857207416723, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.11065497525357973, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6922949060719445, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.396613332153769, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.3399525407458208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.30715858958715775, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0639898620586323, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9902990096427552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4395515735328048, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.808331097977268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.716219435023228, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.07622176083416035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6541093064088768, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.94896292757454, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.8956634566709285, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.63690216482369, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.282495533643874, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0304147808219621, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.151526040164519, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.0183015820990549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.030168070054696905, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.197810194007002, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2695747055943654, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7770410998010062, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0945252786399915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.06996300993127724, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.6041745187732026, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.0018667079440458784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.029967723364862087, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0527270893102636, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1484777701605775, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12450533973794359, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1028666728633114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3736551076776019, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.3253795235319497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5234644822513221, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05680390501097854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.375358070765591, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.160394227415432, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.9136270063823426, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14770863948629065, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0773620099674655, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0455601099272362, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.0994864643211133, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.961855937497835, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.9732690137369175, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8889201756668219, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.038435806912045, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8753295365752359, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.001774650106068143, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3660087757468597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1369730155656796, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8815282802450203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.14049425575407004, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.685118668995312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2334617319622059, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1356597354677294, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6652450792001137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9226756408506558, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1103889970061689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.472918689562229, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6323491416934065, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9296334699530981, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.188449262344474, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3368927593668385, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40365515098103044, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07949453080538263, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7101361664034024, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.23540356310314503, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.005103462235211, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1518799589353188, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8430033148023681, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9717882735686099, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.45928873803270076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.741674603348935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.229908446129433, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.9972899725531468, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.358126123183169, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6150131695302845, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.43807749259288853, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7281190383321291, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4118097510718792, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4855293773815497, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.664576437359702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.16660725577867153, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.140873666773183, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2964143446876475, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.400985768153373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.043666513932754, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0738043093339957, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3334181544603405, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7369046603571503, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4427467025271623, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.103186985486099, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7488936745716104, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6584057630954572, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6677416123038376, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1666094045695938, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.3792220345015265, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4191950550580299, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6584245153695683, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07682660961794674, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.196655913615448, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9114634149331091, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2616725033484832, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2465507335039019, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7555255557331024, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2726909620237006, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6773496495687987, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5210900671838037, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.80685136385791, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9315937014417338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.1715683165556183, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9270330828904143, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6883339774911796, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.6365382043864274, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1352941254220084, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3672256366955253, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6417921766309753, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.544817059072907, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8535364461154902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5118369481478318, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8001370106069399, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9763381663218809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.587866416711653, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2684190244508073, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.826655022997362, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.32714600419483864, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3959488239088254, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.107183305982426, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1328561756986857, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3082321774900181, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.16533208286139045, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.34544809141585, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1332931582032404, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2668615649624346, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.5997791459335824, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6711077897979736, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8980767055109649, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11276700054014599, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1699553655679953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7984083052489324, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0146775370675423, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.28635105622815105, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.346772198535608, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7775132475908313, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.008653382690988, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5568125692479224, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7712369859488095, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.0775533713554695, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.37509924277003215, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.8151900867315485, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09531470128635045, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7018970733231011, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.4624227109630255, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.725014471250432, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.40013931648776074, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.747438963792435, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0633434639958779, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.210029866651482, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.614043392496727, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.171399097057326, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0270835799444935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4169892110162086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.076216926054474, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.35750574135927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5503213150164468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.98424729111694, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.013580319132018834, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8816842544869062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3430285583129662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0427786541293935, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7905819623054187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.834418233859511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2722932925657395, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7345521693818113, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.1989461865891604, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0209458703138892, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.37546625467386, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5663819544621145, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.457654942493949, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8707232353369465, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12397060683454209, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.43772825420467765, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14102350326338575, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.510266124683481, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8409828083968636, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.008482221126783, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2256110587016797, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3987804034266311, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.0932650802683312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8587268536051716, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6228150482866535, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.351322248088348, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.6726969554177678, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.050781291959030916, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8489612597447265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5801736934082109, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4387446879899985, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.7607529978243386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.2586752372360746, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.3631343295529312, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3143874555334951, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.8983474948950523, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3215535748092393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3708754324896555, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2237009115460209, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.521914287096026, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49917737215458013, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.07900061460556851, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.689630510446805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.109403176919826, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2124405046440065, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.087127509119667, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9853081022908767, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.083753774394017, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.43510045673989417, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.424642604287934, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7478711618396654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.0006964789718059139, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07701303155583739, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6231851657967513, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.525725829416308, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9154184658256177, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.428031538056911, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3544136606944591, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.807000664666929, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.27129410667414644, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.817714470100056, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.23406960819949038, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.0735522247947844, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.134123752356297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.470935332157187, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6495243263148491, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0138533366937492, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.40366018197181597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3075944844260825, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6840152681568415, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8459202825699863, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16189782694131727, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1151605154120354, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4907087710464342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5539690333653822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.8680310773699156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7833296351972183, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4677185106647723, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5843487734359285, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.125568181624814, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2047762205667105, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.05877167040913123, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.08238890144713623, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.027572269973864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.441998242443606, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5401076185798255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33333808951586497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3714210457246442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0504134726492897, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1167671774474117, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3897382322779546, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23611775029336374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4625878209266575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9828985696137869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33333808951586497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5420511383736278, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.225468967429495, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6135351963232482, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5539690333653822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2986548940388237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.39763533917418115, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.08889568293259045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.19315753763509602, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 4.261054529265053, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2207447479936242, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3184847160520832, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33260214650054676, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9933399415957529, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5981105010768831, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.10026594749024614, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9494133160843068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8666360941921143, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4907087710464342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2157219300646025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.520464922548721, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33333808951586497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4621304399581707, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.14523498342308716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7555118420376228, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4907087710464342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5034063703083841, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7185108891556303, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.016422442136304144, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33333808951586497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33196054646426887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2888224411649385, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.6652445865038015, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2688492495702008, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4907087710464342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07221210729847338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4588557463525749, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7110228547557216, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.41846199453874244, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.39409184626584076, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9323856682874951, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4907087710464342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.181400651879503, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.302479311702495, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5163632138221519, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24233941544062854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8364014982197738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9827971010928522, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5539690333653822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5525491113396346, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.20515685881703175, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33333808951586497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4178654092135748, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2736217630215816, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4907087710464342, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5539690333653822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8672422571600722, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5991163970715097, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9916214239467824, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3832636163758783, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6724807834255928, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.536300788351798, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.9908029713360307, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6144484043737903, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.47126167137933034, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.06430626118494631, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.207093507096059, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9976034907123772, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1713802921214396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6103621298477901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.33333808951586497, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.704572685687195, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5706510527359412, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.640788273040827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8583642514048015, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5539690333653822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1025662246533923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8140330570048874, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3875799755454725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1075850051564284, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.17193340382796518, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.038935124261447296, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.043108748409216, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.362946384992745, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 3.076512051072994, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.814216645532491, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3421145506362895, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4250837097755703, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.1377842484164975, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5942251354551684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.38355579195507905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.584494862897147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0906232131626743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20897257400734515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1759072772164523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4697442005931367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7605210509993954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7235386423114205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9863837377367464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8542743456462536, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.3112287406227754, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4992827247220559, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.205207628543712, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.23550365576860738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5942251354551684, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07311232504959597, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.584494862897147, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0906232131626743, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20897257400734515, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.33270965608401837, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -3.131256855359468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4697442005931367, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7605210509993954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.7235386423114205, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9863837377367464, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5117351263808785, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8607506221238983, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4132674414854698, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5883825046006164, enabled: true}
species:
  - id: 20
    best_fitness: 10
    last_improved: 42
    created: 18
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007]
    representative:
      id: 9919
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.3057424898634919, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.0818008905428864, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.08341613553993288, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5286378282158797, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4289557557877957, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.8418054694059669, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.9208410150945048, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7866384933516499, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5775422994069462, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6140304256701564, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.007390733113655679, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.144147910529201, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6515086830735224, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.1395516993690036, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.3199110939803771, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9121026232275129, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.39644556211799253, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.018913379782189543, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.7893184517050427, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.23467161031816308, enabled: true}
  - id: 109
    best_fitness: 10
    last_improved: 91
    created: 85
    members: [10008, 10009, 10010, 10012, 10013, 10014, 10015, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10029, 10030, 10031, 10032]
    representative:
      id: 9938
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2555432748973178, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.8555922566777322, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7334411233520148, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6475130323885654, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.3328550763171181, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 3.8357660966938414, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.222618875088665, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.3213283006298434, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.831314176294312, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.14886232973704022, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.4439317380975347, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.4481788049864505, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.582603225232241, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5281981699774183, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.5059916969616058, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.8933185262687144, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.3147742320486838, enabled: true}
  - id: 119
    best_fitness: 7.696834765725025
    last_improved: 99
    created: 92
    members: [10033, 10034, 10036, 10039, 10040]
    representative:
      id: 9978
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6658008452119968, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.5573847129333412, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3791169146054945, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.370291665076504, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4988204039105413, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.4471109862149729, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.7851278463835671, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9536052133519459, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.12042302218222, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.6406139111124747, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8044741427148496, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.8323129625964565, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.2745230372558036, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7519893704247864, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.2969653175247619, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.5058360984319059, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.4460956222674524, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8341305965164548, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.05122729486608435, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.477400377587518, enabled: true}
  - id: 128
    best_fitness: 8.115454106456019
    last_improved: 99
    created: 97
    members: [10035, 10037, 10038, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10066, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097]
    representative:
      id: 9991
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8616514617171402, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.8721076762088211, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6901865994909728, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.9512056447117456, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7185447602250947, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.9556837488373602, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.9712216157868445, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.2918097488936229, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.8722872755088917, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.6179297720365792, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.1242640100155565, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3566392638832618, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.05478057299886277, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2483977792105598, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.17891385739997545, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.42309026390275, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 3.4127486166909655, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3376177989934828, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.9642419486132443, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.515053661565108, enabled: true}
  - id: 133
    best_fitness: 0.6780775025864051
    last_improved: 99
    created: 99
    members: [10011, 10098, 10099]
    representative:
      id: 9950
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.470259467365806, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.5680041661386581, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.49197529466104717, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.109471906021059, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.8623629714392083, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5136801323520621, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2604866507821376, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -3.3240368708260393, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.445527114308369, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.0547583455543984, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.45020756746458357, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.8040675677272064, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.2785078763146818, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4305794315653515, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.2452371682464096, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.48030275001718103, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.6410736050745727, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.5370845150848054, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.24616335668249972, enabled: true}
  - id: 135
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10016]
    representative:
      id: 10016
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: gaussian}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.8525231645870384, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.754440042681352, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.49197529466104717, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1829503592997153, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.9637075771393676, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6193656731974977, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.1029364948943043, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.851358031305314, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.833907223174294, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.7373236175429035, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.3719142776746043, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -2.5791633390494484, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2091884260049532, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.0373328930874193, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.0045916001975723, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.093010042703873, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0266389796782665, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.3741790595113836, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.28263120762479643, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.4702227656400201, enabled: true}
champion:
  fitness: 10
  generation: 5
  genome:
    id: 557
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48169531903880963, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6891721291392126, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.055712923065317055, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12717990203122143, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7179244813919697, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6009565807826875, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8319971397561714, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0651883594664695, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8576748131219116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6732902238534808, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7263204367264248, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7599995260328365, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4328195970515485, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.0708937361318174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6541030808261912, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.2213753359230095, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.958351054178354, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2547478777886807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.14469028301172948, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9426000355565706, enabled: true}
history:
  - [0, 2.3625839906777473, 0.051621897203525835, 0.26947177304518516, 0, 47, 3, 6, 20, 0]
  - [1, 3.325432490534448, 0.07214045980915502, 0.4160097091508901, 0, 194, 6, 6, 20, 0]
  - [2, 3.325432490534448, 0.06512863285767773, 0.38140396014998906, 0, 200, 7, 6, 20, 0]
  - [3, 7.074096934621999, 0.2583506832682502, 0.8840912714680124, 0, 352, 9, 6, 20, 0]
  - [4, 7.074096934621999, 0.4413359836342626, 1.0909412945268377, 0, 432, 7, 6, 20, 0]
  - [5, 10, 0.36224948240757293, 1.4241304966948887, 0, 557, 4, 6, 20, 0]
  - [6, 10, 0.40354355336854475, 1.5120642349709412, 0, 600, 4, 6, 20, 0]
  - [7, 10, 0.49617019555944814, 1.8294768231928866, 0, 700, 4, 6, 20, 0]
  - [8, 10, 0.44602919860347384, 1.5220017044308638, 0, 800, 5, 6, 20, 0]
  - [9, 10, 0.34666877917523287, 1.428715957032615, 0, 900, 3, 6, 20.01, 0.01]
  - [10, 10, 0.47349989584745733, 1.5043498165974714, 0, 1000, 4, 6, 20, 0]
  - [11, 10, 0.5644493683800885, 1.554979202255413, 0, 1100, 3, 6, 20, 0]
  - [12, 10, 0.5727423229501845, 1.622998313886448, 0, 1200, 4, 6, 20, 0]
  - [13, 10, 0.5955664243988859, 1.9479407207142585, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.44238047568352684, 1.5439350409824768, 0, 1400, 6, 6, 20, 0]
  - [15, 10, 1.1189331486284366, 2.0039291433799034, 0, 1500, 6, 6, 20, 0]
  - [16, 10, 1.0522866941915086, 2.1682957909235054, 0, 1600, 5, 6, 20, 0]
  - [17, 10, 1.1370105298244102, 2.2977347196133864, 0, 1700, 4, 6, 20, 0]
  - [18, 10, 0.7980162035607415, 2.0344737647876037, 0, 1800, 7, 6, 20, 0]
  - [19, 10, 1.0265782167540665, 2.315282790062241, 0, 1900, 7, 6, 20, 0]
  - [20, 10, 1.1609381280189712, 2.385888916447815, 0, 2000, 6, 6, 20, 0]
  - [21, 10, 0.924990633624235, 2.103407005089737, 0, 2100, 6, 6, 20, 0]
  - [22, 10, 0.7696436769605604, 1.897017154065672, 0, 2200, 6, 6, 20, 0]
  - [23, 10, 1.5506490206115422, 2.865606127037903, 0, 2300, 9, 6, 20, 0]
  - [24, 10, 1.0950784718584599, 2.384972974078973, 0, 2475, 6, 6, 20, 0]
  - [25, 10, 1.4520602870792083, 2.591579063630231, 0, 2547, 6, 6, 20, 0]
  - [26, 10, 1.1516357471945904, 2.4665217251370137, 0, 2649, 5, 6, 20, 0]
  - [27, 10, 1.15605615227424, 2.5114954299757084, 0, 2743, 4, 6, 20, 0]
  - [28, 10, 1.1675370651538928, 2.5282710594112556, 0, 2866, 5, 6, 20, 0]
  - [29, 10, 1.2516315825907842, 2.492197125631204, 0, 2923, 5, 6, 20, 0]
  - [30, 10, 1.066870499453585, 2.2279634544072966, 0, 3063, 5, 6, 20, 0]
  - [31, 10, 1.5018757901128177, 2.7741689497145026, 0, 3150, 6, 6, 20, 0]
  - [32, 10, 1.3657578846650344, 2.6266850733561142, 0, 3258, 4, 6, 20, 0]
  - [33, 10, 1.1923606766431378, 2.610710374084063, 0, 3351, 4, 6, 20, 0]
  - [34, 10, 1.2851695779523729, 2.5683877665218473, 0, 3452, 5, 6, 20, 0]
  - [35, 10, 1.0076265361046826, 2.1932516131197097, 0, 3539, 4, 6, 20, 0]
  - [36, 10, 1.1555633135337622, 2.4237955848185537, 0, 3630, 3, 6, 20, 0]
  - [37, 10, 0.9922310029265242, 2.0187568591747342, 0, 3746, 7, 6, 20, 0]
  - [38, 10, 1.305193107568907, 2.507874728514153, 0, 3821, 5, 6, 20, 0]
  - [39, 10, 1.1710069691097886, 2.405432657731552, 0, 3914, 9, 6, 20, 0]
  - [40, 10, 1.1662484612071298, 2.405014750074224, 0, 4032, 9, 6, 20, 0]
  - [41, 10, 1.3122673749641514, 2.501370374082351, 0, 4101, 8, 6, 20, 0]
  - [42, 10, 1.1939447637941774, 2.5529622831599976, 0, 4219, 8, 6, 20, 0]
  - [43, 10, 0.7782058085273194, 1.8265337800477073, 0, 4300, 5, 6, 20, 0]
  - [44, 10, 1.0298233834682522, 2.4504662080866, 0, 4400, 4, 6, 20, 0]
  - [45, 10, 1.005930331926595, 2.4360391410090516, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 1.2454400303629418, 2.402901797887686, 0, 4600, 7, 6, 20, 0]
  - [47, 10, 1.3442711149143087, 2.7068037782485774, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.844886230320002, 2.8376468130370953, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 1.732247080350844, 2.9741230136161954, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 1.33267528336996, 2.7244519569595673, 0, 5000, 6, 6, 20, 0]
  - [51, 10, 1.4902368033219877, 2.8068062479981575, 0, 5100, 6, 6, 20, 0]
  - [52, 10, 1.991964400575344, 2.820859799074655, 0, 5200, 6, 6, 20, 0]
  - [53, 10, 1.9873915389258228, 3.0653375747882805, 0, 5300, 7, 6, 20, 0]
  - [54, 10, 1.678877616346129, 2.7725052084858506, 0, 5400, 6, 6, 20, 0]
  - [55, 10, 1.7577386048494419, 2.969304038627359, 0, 5500, 7, 6, 20, 0]
  - [56, 10, 1.5940857094255032, 2.932928806814522, 0, 5600, 7, 6, 20, 0]
  - [57, 10, 1.585537890000612, 2.7670338432547124, 0, 5700, 9, 6, 20, 0]
  - [58, 10, 1.2375228079498555, 2.4786032270719516, 0, 5800, 10, 6, 20, 0]
  - [59, 10, 1.5043639619976659, 2.631341696115004, 0, 5900, 7, 6, 20.01, 0.01]
  - [60, 10, 1.2457372577613637, 2.598396229603707, 0, 6000, 9, 6, 20, 0]
  - [61, 10, 1.2902394895355553, 2.583487115262544, 0, 6100, 7, 6, 20.01, 0.01]
  - [62, 10, 1.3488416668714265, 2.6683484039993015, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.4274644906328036, 2.582430290746652, 0, 6300, 5, 6, 20, 0]
  - [64, 10, 1.6865351890914853, 2.936986899153908, 0, 6400, 6, 6, 20, 0]
  - [65, 10, 2.227726308136701, 3.232611108610911, 0, 6500, 7, 6, 20, 0]
  - [66, 10, 1.704262149252766, 2.9894844649961616, 0, 6600, 9, 6, 20, 0]
  - [67, 10, 1.4219675506339344, 2.48426613757588, 0, 6700, 4, 6, 20, 0]
  - [68, 10, 1.8471285738805039, 3.0149992289402476, 0, 6800, 5, 6, 20, 0]
  - [69, 10, 1.6425181434499256, 2.867813518352903, 0, 6900, 3, 6, 20, 0]
  - [70, 10, 1.2390376266002514, 2.6984239501230576, 0, 7000, 6, 6, 20, 0]
  - [71, 10, 1.5470351199683485, 2.7803197652139704, 0, 7100, 7, 6, 20, 0]
  - [72, 10, 1.6677907631390452, 2.842322613629003, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 2.000558620661758, 3.052726504566299, 0, 7300, 7, 6, 20, 0]
  - [74, 10, 1.88300756742606, 3.2361754692246665, 0, 7400, 7, 6, 20, 0]
  - [75, 10, 2.044735837459998, 3.260011239088055, 0, 7500, 5, 6, 20, 0]
  - [76, 10, 2.0452681914852198, 3.1806750219534563, 0, 7600, 5, 6, 20, 0]
  - [77, 10, 1.99256327780854, 3.133896310779654, 0, 7700, 6, 6, 20, 0]
  - [78, 10, 1.5026838807856462, 2.8099700014157136, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 1.515802186632977, 2.9553274510253402, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 1.6465352541900007, 2.985548947034324, 0, 8000, 7, 6, 20.01, 0.01]
  - [81, 10, 1.6119568725871642, 3.057466736773648, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 1.9961653972482418, 3.2092657414339607, 0, 8200, 6, 6, 20, 0]
  - [83, 10, 1.6622644990595499, 2.996232107682944, 0, 8300, 5, 6, 20, 0]
  - [84, 10, 2.122170936746695, 3.3770753025265328, 0, 8400, 6, 6, 20, 0]
  - [85, 10, 1.9490535353395038, 3.1049051223527036, 0, 8500, 7, 6, 20, 0]
  - [86, 10, 1.4279362604317642, 3.0146034081977087, 0, 8600, 6, 6, 20, 0]
  - [87, 10, 1.4419097028765941, 2.8628796569876167, 0, 8700, 8, 6, 20, 0]
  - [88, 10, 1.7090699020443016, 3.193679633836447, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 0.8468150682263665, 2.29225783572341, 0, 8900, 6, 6, 20, 0]
  - [90, 10, 1.2504251983878987, 2.7099817490305265, 0, 9000, 5, 6, 20, 0]
  - [91, 10, 1.4041123038512415, 2.7907094647135233, 0, 9100, 5, 6, 20, 0]
  - [92, 10, 1.4845619867058115, 2.754632832117244, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 1.1307016400563912, 2.294560092103456, 0, 9300, 8, 6, 20, 0]
  - [94, 10, 1.599651494669353, 2.8153984282174234, 0, 9400, 6, 6, 20, 0]
  - [95, 10, 1.3115171164411672, 2.4810264709933665, 0, 9500, 9, 6, 20, 0]
  - [96, 10, 2.6479012794522596, 3.326946705216868, 0, 9600, 4, 6, 20, 0]
  - [97, 10, 1.5017130785481396, 2.886972161724824, 0, 9700, 7, 6, 20, 0]
  - [98, 10, 2.0101266739188905, 3.1274742880821327, 0, 9800, 5, 6, 20, 0]
  - [99, 10, 1.4969960732550256, 2.76913963030074, 0, 9900, 9, 6, 20.01, 0.01]
# checksum fnv1a64 0d40107b98ca4c1c
