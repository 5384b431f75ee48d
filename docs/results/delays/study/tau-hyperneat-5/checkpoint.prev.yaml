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

rng: 7894678076983220852 9303848737404873015 18076064020695642859 1440574544603862364 15073498609852260311 15745352205041138796 15844802626612151081 4439499461941787387 9377329685380052239 4322414270670933829 17015440239452728430 139325541805373405 1350754823032006483 11490656797106574933 13552577439596280750 8807057086960344381 16491274910892270068 8311354552508404049 4482649957863120245 16545564780412994609 3901446178747819072 11560449925037722982 6396400232234566724 3488870793157448517 6365691526634037756 4719895072109294489 3731748009337465038 15806654792300287753 6713846015172961977 1101296777777570425 9283850656910614528 5703683804447928609 17531695557909745278 18305730240989440123 5933451912687198665 17983657412892115717 4396863238847394287 5045379393723700136 15091228064852527722 8854028116947793230 637493326578467056 16008693156910119020 9052781531072697793 7140381541659056081 17632661515929099401 18134899494218133870 12832863701784599235 1768326121937084425 16780457302214969475 9913868903358299667 67972824466194374 1677121102057311627 3902325150248150021 4509795173543637127 2525534338365872119 16935484507865359940 6821406293093342270 15548574811434090640 17938350257155009377 6632125620437900414 9225417669156600772 8342613004974402522 15870719770842856984 14542419304979824710 14618333747183510936 7892549943189485019 11183907003392940041 17828282624415342932 3529895305270981866 1260755465455264256 18216002868386967883 9726208550639748000 11031886756965908299 6185495453754959297 8588639124595343438 7639040115315242809 17170923401891374604 7203837469699346126 17521927718334211422 9267157170402604204 2161750827236142898 17392102736008895708 4401648828257604802 4589050500735953632 8804655597422913822 5479117679281955687 9327287533681535180 17489599554122356699 226272805583184155 11462886705005385731 6015666576817482866 8618895925566741529 11701937496412519362 2761290941881558672 18363544952467651717 8246757937478155251 14008714572811144868 12515868405775805152 8487065417120151664 14182534094279112465 12026720318769946640 14336782828115189883 10960978447542653871 9563525412289661015 14206584560316297101 13300697159733707254 4879260865069448653 9611131598215818287 1429347797417418575 5983017343475542429 2830259353937835078 14361524287758619420 7471882358251895481 6646770262285005100 4415664075782984590 7533353330834529506 7717180744917450423 3335960980891515912 11883653920066456249 16372281889361083592 17391056934861896505 9382943255829615802 17712179898280027191 14436639142226512232 9949738167306847829 12787799886986860307 1276766958868651469 10543392136195671897 8639282398051431650 18102504292688741824 18378982418385530565 3595396000073143064 18293273663590896227 17804054038166406724 10041550042868525599 13646875268583313531 4053286663709411702 9187468344484726575 14286852729212048958 11853996848066011263 3159495258210378338 14224159715959427510 9542900060025312722 902637296665204994 3531518310328109881 7640126913871363442 14520070226585797389 241314338347392351 16432952039966948905 18368405177030638288 2160694776679475029 15075373552846512544 14055739426405512846 9468086095427527299 5738693020880632821 2431109773417431155 5680276060158292541 14981904215299291818 18440614753084286254 7600967854253705306 4843155523025411881 13396303884506794530 16668436013246914243 6995175715285469368 982972621818414668 15040532170342213186 8896812811087172335 13191783963396566717 4186432469201443433 15641101305121248892 944663869779108801 9427671257310317603 11056403525743437289 5128314598893854485 8973814668479266081 6855283071467377530 341079872033085055 8658295679835315657 11584654222529430998 17888413653270029439 7917622637055726861 18013215771067426970 12268343744796861012 14819818673808119236 8396552230881060234 2695032185133757748 16613422318150955422 4052257291677092886 12356765395726765047 3703996388398601532 11135024241324142462 1791145953971353177 10907661884364362442 3059730549815134234 10439309321678038344 633122727426661881 3908520326993871521 8910925166614026288 7700981212727821379 2697119292351413302 14676722151051008 6264679060684657254 13878765446967623090 13363502031492649675 16080140370216376325 13557672751976385284 1067640899235634300 1109055564372747939 18166523420954429044 17000878398161416653 6471405359030100891 16228740308463393404 10101694800755667031 10631816348594641859 16438796817207249612 14770500590410686614 12166726566840772670 9314980885098661440 17814958414655918148 15130282122755987909 4077169340353047925 12037622539152255625 15575004154724731164 14147348434405944135 11153461966184346671 3823798071095882336 8632817396045467498 320740617143784965 14988968428344092097 4862265468796396527 200095423796426178 13119879166167531706 6319372045209104525 694595478926215923 4012092075479486319 5814113738341519532 685989104629259604 10242802148227028995 11084128927870502482 4296307158758443575 11246278047013338565 10608554053324385479 10264722409419273388 4077642383015481512 4513057526823582299 13690443254555900899 17442278479216028201 5983068905150956404 7307381884255718463 8341592972782836736 8915372129464702282 7216293680721803875 3738330537625799324 2651029112854044307 16742529490221202343 18359810425007599789 15722425414802478288 5892856875320079859 130391696382252506 4208072506347872626 17627625023530322443 13030399631220717851 17748952068589354107 9312501623491568378 15003696706770555801 8776714875304202990 10038994242034393746 808730733788685712 13038292816746187246 8112001007513493583 11240303765514548055 14549385581155398530 5612207800369109129 16854154534480462038 7916635047108512201 11526525953236674741 165042812656479779 7694533382665596289 1076198119099375997 5796049704447438541 15435423710469754454 1530411871566662404 4207600108052734224 14765664342103531222 5850703562580435088 5808639151818889494 10642799166326794676 8882137408259917933 4403307030221131562 16671597573972341405 6279008015768168832 17808801847624885051 17191108890305228932 16053030220647187536 13119175577993256499 15456788066574560247 1725542433488559557 10797145961766195237 14141878201297896081 8413097139927703315 13652791001926453045 16899346830851038638 16479735732937243310 15770667372600616486 12113048774675685460 3816344356930982348 1213840239881921946 625346845270482985 6280276278594719214 2469128050575413657 9244661314182172943 7275093367335537993 12
next_genome_id: 10000
next_species_id: 144
threshold: 6
innovations:
  next_node: 14
  next_innovation: 30
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 13, 28], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 10, 22], [2, 12, 26], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 11, 24], [9, 6, 21], [10, 7, 23], [11, 6, 25], [12, 5, 27], [13, 7, 29]]
  splits: [[0, 7, 13], [2, 5, 12], [2, 7, 10], [3, 6, 9], [4, 6, 11]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0262216498924848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2219038928508232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5187579425868023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.59114818235354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9352346670365681, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08377849995890396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6185069907063638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7660990698673893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.556861514309828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3504354986923113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04299646833450854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48702158372240384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11101828034864053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4172404699384792, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5517562300172687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9749732843199319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.636077952629282, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0021658364051014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.175133966832055, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5092776402921784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.379918566313863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5069401545435597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26139116408948965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6210074637132903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.556861514309828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5563328411416177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2443002803752585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7270716754746868, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8431494694035926, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440491389506702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.392250869330448, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8746554341583364, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.0021658364051014, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.086198701346266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8870658548515133, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.59114818235354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0988755308000178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6745092123065355, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6210074637132903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1561129357822306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5563328411416177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9135748556888017, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3215352386730641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0656911485528493, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3178251727972901, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0142041925408401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2498550851596828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3385578644964738, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4827125515398272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5403267723204168, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9727303524751165, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6771480066765445, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.19397244223845944, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8537320559395165, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0988755308000178, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.51415758631451, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6210074637132903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4765698249398218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.556861514309828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5563328411416177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2443002803752585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.7460933316198624, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5519213939465474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0656911485528493, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5731424412739257, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0142041925408401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20396826450144645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4001668216533905, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7783903923660526, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.636077952629282, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0262216498924848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2219038928508232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5187579425868023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8553856481267932, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7163920913004957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26139116408948965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6185069907063638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.556861514309828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4055819202117788, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.050060488566393335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.0209081251085403, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48702158372240384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.10845215561334053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20396826450144645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17709958110329185, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4827125515398272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8389351148295399, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.01517743487818, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3571516694481693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8514546380615169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.42944754377149846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5763308368513491, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.1122373239498726, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3367588376891777, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7120942552538223, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.338226097490318, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.8283375327455292, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.4627149796539003, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.03619556781065545, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1041693029236836, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.3283830577503495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0465843107815864, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3123435366305112, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3778028691111373, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5092776402921784, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6665076148925513, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5069401545435597, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.46098264809809797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0276216667965465, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.181818516431346, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.556861514309828, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.186798113549039, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.008691068066272623, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8556285039684983, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.5641375244856689, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.09609170129267, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7102745475613842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4440491389506702, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.463438429685619, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.8035939749545697, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0262216498924848, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2219038928508232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5187579425868023, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.59114818235354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3943951548713542, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.26139116408948965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6185069907063638, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.2988417950830113, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5563328411416177, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8505073855142, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.606495013314248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3215352386730641, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0142041925408401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.20396826450144645, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.373219647326113, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9749732843199319, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4218583731364287, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.295067140808505, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.086198701346266, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20275897870645837, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.59114818235354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9352346670365681, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.08377849995890396, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0554155653639203, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7402588763640354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3504354986923113, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04299646833450854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.64856099534007, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9834326421846815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.19849533907656047, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0142041925408401, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2639298400114236, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5517562300172687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4827125515398272, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3127519357469222, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6964476318362631, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.3571516694481693, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.45303057031023736, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.59114818235354, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5357683052776068, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2836419247773465, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6639642776332388, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12019422162877358, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04299646833450854, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.4469865671454594, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48702158372240384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5562662746428022, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.0898795504873344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5517562300172687, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.545315372327483, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.282405670740447, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0013596099473023142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6401488638235653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9709172650856097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6368876054500903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8607633143404319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9922093474601312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42085166522418715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7605037771386467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2882634418259433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1756168598017376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2909982831958575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6870113454838581, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1057421725944048, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8290134908211154, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.097346812815763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2044662199985639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3750136390731627, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.939956363506963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8291768232253327, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18141941776207718, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.666240213234894, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.474498827030877, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.11323148879675228, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.098133268096541, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6988502884574369, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.7185945747062628, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.207613051571555, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5578228517378562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2230201326614214, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9709172650856097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6368876054500903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8607633143404319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.542469164646758, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9922093474601312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4020193521655747, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6025104818369083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.19182386323013498, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.97036076122033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2882634418259433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1756168598017376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5627889184644175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5003728218287901, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6944626484039982, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.994096325012102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9234899702954928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9709265637400422, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8643109690506465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8607633143404319, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4646650675320968, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.10272296981805368, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.02910717874055252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5300388947668155, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6162091953186394, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.994096325012102, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.097346812815763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2044662199985639, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.939956363506963, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9558688465655135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18141941776207718, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7658569503768289, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.46109193236966267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.049045408841869365, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1756168598017376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1337569693515177, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.3915604558300025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6401488638235653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3114770261151025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1847011406919732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6295675636259833, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7244511113775223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6005588974023753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -4.13975666049595, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8366617550868436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42916757654086823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6025104818369083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4500004785153829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.97036076122033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8094241715274738, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.426882742650625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.007038277933070547, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5003728218287901, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6401488638235653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4006303774426283, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9136632925451718, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9709172650856097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6660635138551523, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18141941776207718, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3888638509155375, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9922093474601312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42085166522418715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2838376817615424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7605037771386467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.07563287898676935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1756168598017376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1337569693515177, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0013596099473023142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6401488638235653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4772636855567598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.334328757007052, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.063047885736569, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6261654384828914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.18141941776207718, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.522261311959093, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3171008821906374, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4099071893234812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3423481361371223, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.31624497757796466, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1756168598017376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9190166188840365, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.1337569693515177, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8833176642689584, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.097346812815763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.43054273896465756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8914500468003803, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.9454058378861747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9714531627999197, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9922093474601312, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5057624883040959, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2882634418259433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1756168598017376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2909982831958575, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6870113454838581, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5578228517378562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6401488638235653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9709172650856097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0298572633071519, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7244511113775223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4521045112969935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3582561369853337, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42916757654086823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9965169367136906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4662763746342964, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.97036076122033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2882634418259433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.213161834418897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.007038277933070547, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.4870375054920921, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6846121652300723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13377773985192598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.890731752972406, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9709172650856097, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6368876054500903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7244511113775223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.720757093763893, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.0383838629187605, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8366617550868436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42085166522418715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4500004785153829, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.97036076122033, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2882634418259433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.213161834418897, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.007038277933070547, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5003728218287901, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0013596099473023142, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6401488638235653, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.4657921169787027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2064332227587313, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1847011406919732, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6368876054500903, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7244511113775223, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8366617550868436, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.42916757654086823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6025104818369083, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7605037771386467, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2882634418259433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.726999565947328, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.007038277933070547, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.6814333281473249, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6933635470822848, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6874463336432739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497574310482195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33164033070741883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.928731917451436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3608119335081437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446828668445814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43959938450653424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14613307296547684, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5485987973924369, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.5177897515690764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07113324719989955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.170985268426662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22842678759375407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7047437193627644, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3578629824697765, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07662893125350141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0995354613603976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4918581029585802, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497574310482195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.17711766993584616, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.928731917451436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5671421507396717, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3608119335081437, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3204437207504064, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.24505505636378175, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.477432028918013, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8316999669742886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7788000594945093, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.133714208877162, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7332432344071558, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2410399591749588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8588409698711295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07113324719989955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.170985268426662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.097012771860037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43959938450653424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.07242719886847, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8624289516702486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4670301812598596, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6874463336432739, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6497574310482195, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.33164033070741883, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.9991575771475696, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.2232875506548497, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.48965128984543194, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6522908862628658, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1128807336267217, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446828668445814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3939491182694217, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6198351571395053, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4228617978591413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.808879394247286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1327062027742714, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.26703010271478655, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3069853723538, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31808070482071027, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.23575928692665232, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.636888790604508, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5224765947578836, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.025011014086203, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8047886652056362, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2410399591749588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.954284699348469, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.07113324719989955, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2776543848336492, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7408200891755976, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22842678759375407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.046592976417204834, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43959938450653424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.07242719886847, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7098643918694494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8971972149450542, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9186255845073421, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7571452811801747, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0163402244169781, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5831601474344126, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2410399591749588, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6073055307257407, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05486294927456986, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.928731917451436, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9131547263813518, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9342457320731286, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.30887437884332203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5446828668445814, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9205171398522602, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43959938450653424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.012413175576681, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21320903301139027, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.014374177945418842, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.1957422795881354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0380293939616334, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8757245286814496, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.8588409698711295, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.43752783141403523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.5894558013999793, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.269930171321066, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2657751973019389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.9087036020527796, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.170985268426662, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22842678759375407, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.23752184158087541, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.43959938450653424, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.333944653625599, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.274878051789405, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7540389410477547, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.074163756386924, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3143357342901627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.058625348731865465, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2287822490752909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.838215698264177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.889995345369968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.027282721825357514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.4657871606937194, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3630154490445285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1461037629287701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.69087111588723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.31294231216585705, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28727831625518285, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3032554782020267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.099719151432006, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.12010650296054437, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1763756897241762, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.143213248347569, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30114690034324815, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7453140676007441, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.27930747521703614, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.946910588118019, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3957530039285269, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.54522920502477, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2101711341341117, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8634760589627775, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.428478827745744, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07662893125350141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6414342050882715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3143357342901627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1790599190028752, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0687991088402415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.058867260633184315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2287822490752909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.925977016956946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8008773345934725, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.027282721825357514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7191822055887327, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5032998066662182, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1461037629287701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1711773273491293, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2300031571437391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2246022353680729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.4406526108788884, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.099719151432006, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1314470569420367, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8476915501755274, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.074333718830187, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.009128943435058101, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0671752070633136, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3544923751633166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6414342050882715, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3143357342901627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.16781680010289013, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.058867260633184315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2287822490752909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.838215698264177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.889995345369968, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1010933335146203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.2624975073056377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.604132468180359, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1461037629287701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7994354991129202, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8856000899001981, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2300031571437391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2246022353680729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5821330763206256, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3032554782020267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.2129743910355715, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07662893125350141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.1543356534030407, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3143357342901627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.058867260633184315, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2287822490752909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.925977016956946, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5301938881748569, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.027282721825357514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.9580093160588135, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.616153447492583, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1461037629287701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2994474145844235, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2976541589054235, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.93212378298087, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2246022353680729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3032554782020267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.099719151432006, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07662893125350141, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3071464614008, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3143357342901627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.0687991088402415, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20959445312647468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2287822490752909, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.130021859356061, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2770113574805029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.027282721825357514, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.2624975073056377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.3630154490445285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4327860767234986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.69087111588723, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.22577703480002545, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9919543541645512, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2246022353680729, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0847560429513294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3032554782020267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.099719151432006, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5578228517378562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.3143357342901627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.82958797431895, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.851942097022994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3694650318939765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.452327817311133, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.751337330782233, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2770113574805029, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0025917149347157, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.2624975073056377, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3146325768839346, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1461037629287701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.2300031571437391, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.28727831625518285, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.3032554782020267, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9173232645801654, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4154967374663245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.299618936087502, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6790815872196161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49327718080870975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8757742343639223, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1053251570064013, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.077856670017373, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4897407077305462, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.0901940817273696, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0761824903939558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7182943700142539, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9249235405368887, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.642998863563859, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.065096042337066, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.044949981080835, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.11640153483880655, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.967429823785801, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29066551824474396, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8391208585165342, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5773094522458588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6316520468034532, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2194040943410991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.531429672221265, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5603820600840477, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.317812089181427, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0723927471365462, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5697764904116499, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8685025068878958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0206139902804519, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.074205726416043, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8960368753440466, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.23079297491526624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0465843107815864, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39528536804569736, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.0914085008395125, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8621182674718129, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3262874228819755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7603524572063561, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8685025068878958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5773094522458588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0761824903939558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.827360496409998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.6785754840214278, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4154967374663245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2917213226087467, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8685025068878958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.4120714239694165, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8892239174891476, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2095383488735107, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7979848721416468, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.017838845774951623, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2194040943410991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8800525110854567, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4154967374663245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.524237781492651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8685025068878958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5773094522458588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0761824903939558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8026647317616105, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2194040943410991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0465843107815864, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5065686896132777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8685025068878958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.261810281591124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7941480785532802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2194040943410991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.0465843107815864, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.579401042506493, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5651952941995848, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3591651328446734, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8685025068878958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.83046479761032, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5773094522458588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1468046308800561, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0761824903939558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2613588440006565, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.602381268098592, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4083288469144355, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4154967374663245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5065960361114563, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.784587298179488, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8685025068878958, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.623168264967485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6145713380519466, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6844772536365507, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2194040943410991, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.631027469686395, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.4154967374663245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6320504943102891, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0368141231825359, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.058215145289930215, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.525267556656663, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730363383201596, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.36529192596987703, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.5773094522458588, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.022599626575141415, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.0761824903939558, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.38430847069722374, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.49833152672689, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0850073443337682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1452496796685552, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4253491383247849, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.143249502966384, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.0354530823907764, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3430862748710763, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.9422908921997726, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.144378272581001, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.062171192294914, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5134919953684967, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4911153991695687, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1570761175176318, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.1927902766702576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8011506733604439, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.7405184732205434, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32767477608723106, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7594720587469879, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.802446247486017, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2898308778917643, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.00699972377831104, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5897581771526703, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.06964209305622715, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16735774161695302, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5175866245057841, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5434021818828578, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3611797374716312, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.058585965654448, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.282167499278553, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5753432886407073, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2196972864612303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8786911774836816, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.13915813022337925, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6322034357663344, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7586654484949734, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8969524190313956, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9104923993614915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.09666910446980198, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8618682365262408, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9083893024377512, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2833586156583515, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.63005136896247, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.699191308450362, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.870681170597386, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.399026619786894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.337846478840379, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4623158573757424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2779975920629572, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8396608156775165, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3786258090777541, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4909776172661748, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.47110077906893877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5404843188027122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5129249266307208, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0821839731792045, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.816468934855572, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6842605790395256, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.4240094519206151, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.3871198415633335, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0402074194734587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9350743023905695, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2999837289678404, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9928184404482328, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7182169445131583, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2867723784152231, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.2178659351957375, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.13714056799831598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1441704930979895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1886469178638293, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.598463232158994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7878823615112668, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.24024694476956054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1942665149487831, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9158560031476162, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4721742597646479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7307499873283019, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6592023428903993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2697765854765415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.331945945354931, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5339837685028832, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.565437082779865, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.511888311155841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4087234242019668, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3150528759079325, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9126915621096241, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8678546855851983, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2884301359451342, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.13906075643893767, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.967568792114713, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6357333308418252, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9757151833765232, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7109951319047704, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.348812385420233, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6851658171289903, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.273090844068686, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.012514391816266235, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.681776471116607, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.4989290291068136, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9166565936019735, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5672064708011455, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24847247351967516, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.44167083590781425, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.18525242387693863, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11438496770111262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2968523934624119, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.213335627557053, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5438829907481386, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7736939375167747, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3573513065903247, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5316259679644755, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9182776220963342, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.12436005957567664, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7390370202298804, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0070474858983873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9903823270740876, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2010662779043728, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2340925077422267, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.30120839622777584, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.17605977897864733, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.28875860209467996, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5038618342365337, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8084407325521872, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.949140150657048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5997877722571654, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2821588382969822, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5495641749832191, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.07643205780150786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.008945910373546442, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3339180268201374, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7489525949173883, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.388496466382644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.243800477918235, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4877559564871476, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37480323150370476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3462665389071935, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.12963530935146328, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5067905840873675, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6898763756093493, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9181306399607518, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.7788969860938604, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.43022813234041, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.46619560459296583, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.071152722713416, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5968480728471168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.06263768529988012, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1241662215154184, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.357330038972187, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2279430819382665, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5123366775086384, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3981522488704166, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4878271758956525, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.605869518687933, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.40683049529012494, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6584222089228353, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03593596461277783, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.306324822483169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.08299232673923335, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.37621218820452706, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.07210741614764093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.592832840633927, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1156081131557123, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9706222342775603, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8629998661810248, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6491965700243619, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07508992927291203, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.007658462979574, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0710171480918886, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3801649252089221, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.413019314642231, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9586857842697418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.8381817892894967, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.09447580213417278, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8323623026910176, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6738739492781318, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.366712097404083, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6789619055122678, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.505751108936764, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5139627805745717, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.207340156546389, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.431150488976424, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9783952166666505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.028980038712814182, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.318734585507215, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7072318710004273, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4183541037310571, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6983515342095044, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.08757672237396863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08209271655352715, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3553136978549071, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.479033890036767, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8404405408245195, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9207901901096402, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.5117871444487812, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6862059459148422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5694543931528085, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8213052000443588, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.043674388358979965, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4689846862881593, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.169521538754151, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.5824033297070597, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2970948600528809, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3479305493166098, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5271530787079618, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.789445881732814, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1699453846938224, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3551171594773306, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8327080300823342, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4960641287766536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.49309074071828185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.3651174355983486, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8835733639689833, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.052776202777533206, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1806617301521203, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1322542363277472, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0743391080185896, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.336146200220639, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.050500094828033, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.97560971842735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.8352671751943825, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18758020166893377, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0021698821775544, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14559363775637663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6572264515830102, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5775140542878723, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4497698275286254, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9860496565629779, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8267828230442134, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5361054326925063, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6665731744686467, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9444295099995847, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.36793350310828554, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0506111535652398, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.308281088746767, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4090963458841246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3648789329971225, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3592106301896982, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9611429426147449, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.480707651262353, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8493502499907933, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5458630037861525, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0103841998212715, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8900514809252913, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.19478222555358035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2794285668090627, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3235073598162677, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.20072757322419063, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7339433233677506, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5830132152878233, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.22661544048557114, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.4215849494824677, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.6324026394883795, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3352858085708468, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.04487032795450774, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7178512861871265, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.023924376861893526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4784043272114752, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8114617651708671, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3981659883963725, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6708044814384726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.405092484168533, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.42401373230197503, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.581609424738804, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8508655467673508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2928133663136365, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1888958425877043, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2962564053819434, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6210753700676329, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23944153320780037, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5103798288333151, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.046269909365121, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8061038577515597, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.510044317608401, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5558221597921587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9571681570099901, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.24837368290224174, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.555878438714295, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8716331724205914, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0744092387594465, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0598512554570612, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9194261665458954, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.9273973173912173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.08199284736294331, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14896561075272988, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.280889199871971, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8102756016272821, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24854078732897467, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3160174794192763, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3579600988798983, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 0
    created: 0
    members: [9900, 9902, 9903, 9904, 9907, 9908, 9909, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950]
    representative:
      id: 9802
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8045137530948874, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.2525349917546547, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.41108140639150903, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.386676943777953, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.0988755308000178, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.264871488672229, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6185069907063638, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.964162269281301, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.114349004805937, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5611723975613611, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.717250443973384, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.3837266800658155, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.7062700227067233, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.2230945160850233, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.11101828034864053, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.041914753169407806, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.23480414685284123, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.016624688189364523, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.636077952629282, enabled: true}
  - id: 117
    best_fitness: 10
    last_improved: 84
    created: 83
    members: [9932, 9935, 9937, 9938, 9939, 9940, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9973, 9974, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9990, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9833
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.07662893125350141, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 2.1543356534030407, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.286166404080552, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.0272714372772425, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.751337330782233, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9558688465655135, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.09430059345617922, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.348103342630082, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.95075384944777, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.10272296981805368, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.37777723671223495, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.6995425407869318, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 127
    best_fitness: 10
    last_improved: 91
    created: 91
    members: [9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930]
    representative:
      id: 9859
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.5002846415073621, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.590940063194061, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.829199146198682, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.04292867452602689, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2779734804546456, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7384175174642041, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.49299188770376523, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0543843021858328, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3401073419496223, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5521108766691798, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.4725401846820714, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.3539199053084925, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.2852520759980006, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.4527473251288274, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.04534396017396092, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.8726139873058805, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5446828668445814, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.754715578993883, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.462099388956478, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.9127370759307571, enabled: true}
  - id: 136
    best_fitness: 10
    last_improved: 96
    created: 96
    members: [9931, 9933, 9934]
    representative:
      id: 9837
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8781226997644608, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9997244135491039, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.3072427108549947, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.286166404080552, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.5598183604269351, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2287822490752909, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.751337330782233, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.027282721825357514, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -3.348103342630082, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.22491705586896, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.42085166522418715, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.5405142940645886, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.0012756605280278902, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.7969122306710776, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.6649947267730263, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.3032554782020267, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.6378087928284084, enabled: true}
  - id: 138
    best_fitness: 6.065341065495715
    last_improved: 98
    created: 97
    members: [9901, 9905, 9906, 9941]
    representative:
      id: 9893
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0088732003360925, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.3571516694481693, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.2530626693899972, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.6828607007567227, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.2616333686588543, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.2404523479699225, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.42944754377149846, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7830079986481071, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -2.236351585004387, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.8685025068878958, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.008691068066272623, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.59499585149306, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.02805334152057326, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.5773094522458588, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.8067100822241831, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.03613554314267853, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7461519531613516, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.3771034963934612, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 2.463438429685619, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.0465843107815864, enabled: true}
  - id: 140
    best_fitness: 10
    last_improved: 98
    created: 98
    members: [9910, 9916, 9917, 9951, 9952, 9953, 9962, 9972, 9975, 9989, 9991]
    representative:
      id: 9834
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0135144149651025, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3319059750383124, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2995661855539877, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.2647804818810586, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.37427675077179856, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6609507430215855, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.685516954643002, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8681027877408792, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.3974221615818735, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5483043445836495, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.6460232927316651, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.012405359290135698, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.1447027526634903, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5579071575937898, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9797853453768949, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.2376512390697828, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.27669350208509497, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6405994269725643, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0234348457429074, enabled: true}
  - id: 141
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9911, 9912, 9913, 9914, 9918]
    representative:
      id: 9911
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.026247619898387746, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.1057421725944048, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2201823000622694, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8290134908211154, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 2.097346812815763, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.2044662199985639, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.3750136390731627, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.939956363506963, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.8291768232253327, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.18141941776207718, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.666240213234894, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.474498827030877, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.11323148879675228, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.2402289946134184, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.098133268096541, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.6988502884574369, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.551748542871046, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.7185945747062628, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7150344851657686, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.207613051571555, enabled: true}
  - id: 142
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9915, 9919, 9920, 9921]
    representative:
      id: 9915
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3915604558300025, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.6401488638235653, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -2.3114770261151025, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.5134225289366194, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.1847011406919732, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6295675636259833, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7244511113775223, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6005588974023753, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -4.13975666049595, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.8366617550868436, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.42916757654086823, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.6025104818369083, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.4500004785153829, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.97036076122033, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8094241715274738, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.426882742650625, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.007038277933070547, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.5003728218287901, enabled: true}
  - id: 143
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [9936]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.1314470569420367, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.1296547537864552, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -1.2665024585840525, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8476915501755274, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.063248523119222, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6179216698477179, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4488992013871669, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -5.023301290266062, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.3557178657189188, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.1253980824043093, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.073217873708786, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.058063810696561, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.12272611660728439, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.074333718830187, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.31189530891237166, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.009128943435058101, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.28348325339369923, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8051475320017963, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.0671752070633136, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.9926245496324191, enabled: true}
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
  - [1, 10, 0.10902635145537161, 0.9952324572320524, 0, 100, 2, 6, 20, 0]
  - [2, 9.94385301612827, 0.2906170678753554, 1.2682491167380676, 0, 281, 2, 6, 20, 0]
  - [3, 9.94385301612827, 0.2946690473121559, 1.3522016463114743, 0, 346, 1, 6, 20, 0]
  - [4, 9.94385301612827, 0.19425697167652925, 1.1085535722573525, 0, 400, 1, 6, 20, 0]
  - [5, 9.94385301612827, 0.3161702689620448, 1.45754817193655, 0, 500, 1, 6, 20, 0]
  - [6, 9.94385301612827, 0.2380841497195727, 1.1593320128911149, 0, 600, 3, 6, 20.01, 0.01]
  - [7, 9.94385301612827, 0.3075864996594696, 1.2633781061964546, 0, 700, 4, 6, 20, 0]
  - [8, 9.9836888243723, 0.3379791194012147, 1.603073937632761, 0, 898, 2, 6, 20, 0]
  - [9, 10, 0.3124743791093185, 1.4718447288770724, 0, 968, 4, 6, 20, 0]
  - [10, 10, 0.24900854313711054, 1.0954070199656458, 0, 1000, 2, 6, 20, 0]
  - [11, 10, 0.24086726281860837, 1.1353466425402596, 0, 1100, 7, 6, 20, 0]
  - [12, 10, 0.6816328883608176, 2.012454827761687, 0, 1212, 6, 6, 20, 0]
  - [13, 10, 0.6238500090691026, 1.854135173902169, 0, 1300, 4, 6, 20, 0]
  - [14, 10, 0.8158335637811335, 2.178283652411659, 0, 1400, 4, 6, 20, 0]
  - [15, 10, 1.3034415375054704, 2.9439870306120337, 0, 1554, 4, 6, 20, 0]
  - [16, 10, 0.7575321864423767, 2.2084944498663592, 0, 1600, 3, 6, 20, 0]
  - [17, 10, 0.6721289875456082, 1.8228576635668154, 0, 1700, 2, 6, 20, 0]
  - [18, 10, 1.0436400467557523, 2.7053300477439555, 0, 1800, 5, 6, 20, 0]
  - [19, 10, 1.3710810036647132, 3.1270035114177377, 0, 1900, 2, 6, 20, 0]
  - [20, 10, 0.9654208197383602, 2.5343179694379336, 0, 2000, 2, 6, 20, 0]
  - [21, 10, 0.8015286357594169, 2.3921017154695257, 0, 2100, 1, 6, 20, 0]
  - [22, 10, 0.8462183261153321, 2.1991045698619556, 0, 2200, 2, 6, 20, 0]
  - [23, 10, 0.9259641913760277, 1.9963342663295216, 0, 2300, 2, 6, 20, 0]
  - [24, 10, 0.7655005325889982, 2.215536490587567, 0, 2400, 2, 6, 20, 0]
  - [25, 10, 0.8327643965790728, 2.083565776869592, 0, 2500, 2, 6, 20, 0]
  - [26, 10, 0.8947088154146229, 2.203669135460998, 0, 2600, 5, 6, 20, 0]
  - [27, 10, 0.7524133533253787, 1.898503902178726, 0, 2700, 5, 6, 20, 0]
  - [28, 10, 1.595022271278219, 2.847838576722244, 0, 2800, 3, 6, 20, 0]
  - [29, 10, 0.7199371013102831, 1.8420727306722269, 0, 2900, 3, 6, 20, 0]
  - [30, 10, 0.6578760495650273, 1.5982809515555307, 0, 3000, 4, 6, 20, 0]
  - [31, 10, 1.119796224529487, 2.316314088271133, 0, 3100, 5, 6, 20, 0]
  - [32, 10, 1.4095387232399714, 2.6716983414474447, 0, 3200, 5, 6, 20, 0]
  - [33, 10, 0.7236395518741962, 2.104143258129695, 0, 3300, 7, 6, 20, 0]
  - [34, 10, 0.652633433671403, 1.899523495384444, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 0.48615090794268845, 1.442631643631366, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 0.8501264044238457, 1.545709616279556, 0, 3600, 6, 6, 20, 0]
  - [37, 10, 0.9752927502213272, 2.0851338729373503, 0, 3700, 4, 6, 20, 0]
  - [38, 10, 1.1900295140277628, 2.5268878422063974, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 1.3142947254196256, 2.5867129743356103, 0, 3900, 8, 6, 20, 0]
  - [40, 10, 1.4982434410167722, 2.8798904853728526, 0, 4000, 7, 6, 20, 0]
  - [41, 10, 1.2098517632809338, 2.6670803717360285, 0, 4115, 8, 6, 20, 0]
  - [42, 10, 1.3748545932806082, 2.750596154523817, 0, 4200, 9, 6, 20, 0]
  - [43, 10, 1.5193095809842005, 3.120350289857845, 0, 4300, 8, 6, 20, 0]
  - [44, 10, 1.2135609898903743, 2.6415597975273384, 0, 4400, 7, 6, 20, 0]
  - [45, 10, 1.12455391697276, 2.5883106579454176, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 1.231570485238675, 2.7799685386335096, 0, 4600, 8, 6, 20.01, 0.01]
  - [47, 10, 1.6955602929806721, 2.865007661807682, 0, 4700, 8, 6, 20, 0]
  - [48, 10, 1.350453186734168, 2.82235330826014, 0, 4800, 7, 6, 20.01, 0.01]
  - [49, 10, 1.805727474659339, 3.2148678918252576, 0, 4900, 5, 6, 20, 0]
  - [50, 10, 2.0263872764997384, 3.2994240638493078, 0, 5000, 4, 6, 20, 0]
  - [51, 10, 1.3164118510866498, 2.872040338854458, 0, 5100, 4, 6, 20, 0]
  - [52, 10, 1.9368996521188566, 3.1882045338230314, 0, 5200, 4, 6, 20, 0]
  - [53, 10, 2.0778612297342467, 3.308505243623118, 0, 5300, 4, 6, 20, 0]
  - [54, 10, 2.4388565567907987, 3.501321844666863, 0, 5400, 7, 6, 20, 0]
  - [55, 10, 1.7501018986192143, 3.123209123394187, 0, 5500, 4, 6, 20, 0]
  - [56, 10, 1.4357884447284346, 2.7062792806401594, 0, 5600, 5, 6, 20, 0]
  - [57, 10, 2.1254972375237084, 3.442289116308367, 0, 5700, 6, 6, 20.01, 0.01]
  - [58, 10, 1.5999728567429992, 3.05032691573865, 0, 5800, 6, 6, 19.96, 0.02]
  - [59, 10, 1.7417108436767839, 3.314757398312877, 0, 5900, 10, 6, 20, 0]
  - [60, 10, 2.218588881297339, 3.410987006288274, 0, 6000, 5, 6, 20, 0]
  - [61, 10, 2.56304151607816, 3.734472054280516, 0, 6100, 7, 6, 20, 0]
  - [62, 10, 2.521122859710438, 3.8196490798357514, 0, 6200, 7, 6, 20, 0]
  - [63, 10, 1.8617282007413913, 3.5041047420849543, 0, 6300, 7, 6, 20, 0]
  - [64, 10, 2.517900893129261, 3.807966844391906, 0, 6400, 7, 6, 20, 0]
  - [65, 10, 2.64913060051581, 3.8214163765838722, 0, 6500, 5, 6, 20, 0]
  - [66, 10, 2.0513067117596835, 3.432964322277514, 0, 6600, 7, 6, 20, 0]
  - [67, 10, 2.519610753428444, 3.644342994546498, 0, 6700, 3, 6, 20, 0]
  - [68, 10, 1.6847009514379556, 3.1172111392488184, 0, 6800, 4, 6, 20, 0]
  - [69, 10, 2.289926920901186, 3.4751270287848413, 0, 6900, 4, 6, 20, 0]
  - [70, 10, 1.6887737942527972, 3.2560990027928027, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 1.6505920772237863, 3.147514234204969, 0, 7100, 6, 6, 20, 0]
  - [72, 10, 0.8865003547543373, 2.2195602347599688, 0, 7200, 6, 6, 20, 0]
  - [73, 10, 1.4918342405993663, 2.981956007838924, 0, 7300, 6, 6, 20, 0]
  - [74, 10, 2.4159928650709146, 3.360583393527135, 0, 7400, 5, 6, 20, 0]
  - [75, 10, 1.9325283637258064, 3.3780071225796386, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 2.026599685913936, 3.3263443495465927, 0, 7600, 8, 6, 20, 0]
  - [77, 10, 2.0242222998776924, 3.3056623030530417, 0, 7700, 7, 6, 20, 0]
  - [78, 10, 2.355278983743066, 3.504507188778337, 0, 7800, 6, 6, 20, 0]
  - [79, 10, 1.904739836538904, 3.4036777447820437, 0, 7900, 7, 6, 20, 0]
  - [80, 10, 1.9995846489387057, 3.698311874805748, 0, 8000, 4, 6, 20, 0]
  - [81, 10, 1.908391805646489, 3.29029556973491, 0, 8100, 5, 6, 20.01, 0.01]
  - [82, 10, 1.6804930599861065, 2.9129092024050554, 0, 8200, 5, 6, 20, 0]
  - [83, 10, 2.243994849330189, 3.318329842812397, 0, 8300, 7, 6, 20, 0]
  - [84, 10, 2.1705251034541626, 3.4792807499405747, 0, 8400, 8, 6, 20, 0]
  - [85, 10, 2.3390292542238043, 3.613101484772767, 0, 8500, 6, 6, 20, 0]
  - [86, 10, 2.037544529525975, 3.3900546672941028, 0, 8600, 4, 6, 20, 0]
  - [87, 10, 2.103024893655863, 3.3817037152127427, 0, 8700, 4, 6, 20, 0]
  - [88, 10, 2.407546301636011, 3.7712344282184342, 0, 8800, 3, 6, 20, 0]
  - [89, 10, 2.572251301655177, 3.8113122832766266, 0, 8900, 4, 6, 20, 0]
  - [90, 10, 2.822791487778967, 3.914329290417102, 0, 9000, 4, 6, 20, 0]
  - [91, 10, 2.085606822601045, 3.46753022449294, 0, 9100, 4, 6, 20, 0]
  - [92, 10, 2.255542865812698, 3.552720814715947, 0, 9200, 6, 6, 20, 0]
  - [93, 10, 2.378690007395782, 3.7316320870357966, 0, 9300, 5, 6, 20.01, 0.01]
  - [94, 10, 2.41578038226612, 3.6221382383646197, 0, 9400, 8, 6, 20, 0]
  - [95, 10, 2.320641364916114, 3.2840776157815577, 0, 9500, 6, 6, 20, 0]
  - [96, 10, 1.328989144082121, 3.032283385368123, 0, 9600, 7, 6, 20, 0]
  - [97, 10, 2.6554634711084693, 3.629221545665465, 0, 9700, 6, 6, 20, 0]
  - [98, 10, 2.0371268860538705, 3.4823117898088416, 0, 9800, 8, 6, 20, 0]
# checksum fnv1a64 dd9d5b67c960329f
