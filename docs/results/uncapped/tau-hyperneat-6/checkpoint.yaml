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

rng: 1943096071942319530 3515163268114956335 13953789255015811746 16177529060447149434 1223004792491929735 8685722772317795216 14853590402215849226 13492166683922393868 1200635831413577543 2503559568388475600 8454776358385185550 16365653940988440619 5870793076926194730 18166060204613342930 926615894199786092 2687088452920567557 14055632865674319363 2758992260777143250 13430875747138646940 11332300834968233863 13084237196117835602 8444300072061545033 2692920370593221619 3527695162254835548 12956105498306502544 7669674572540038104 6690651320096700942 14607036576772318416 8669589361189281504 4953053915149454565 7575263817126044353 10740737537458294672 4645207854595557851 9945639523425895862 8633296270825962653 8595903625042813287 3674129600468025894 4866050472810096878 11706477649227813076 4204406729777959386 1451465966353734260 16665281365249345012 1422393595272173238 9186973859428298415 17778496986140504836 8503122192393026944 13446230729852095729 13855159660170824064 17077716994253698006 5525396965109193705 874643219923795947 9634513866635589008 5982597316879921440 13296174631267966084 6319191325880975278 4841913713232703730 8972565220747025275 4715382895070574178 1900948347360187017 4440624562495302821 1710609738854167933 2412839182261804216 11388052842769531629 13374605787370116544 17017604397993705557 6517830559890961092 5154541624151852311 3259216735554086222 130949675835403807 2052408064435310274 1710071124294320066 3615244639498550300 5575775882152396202 3994804876097578919 11054549465668769471 6039247187132971960 1751421180838693154 10085251040259902562 1045261258958413791 14032021548515308265 11329649726251437496 14375348832546688791 9784257381519407784 1905935119295515213 14613719840234557063 13793491577651596110 10850824539268082860 6898568293473737006 18360966876384452995 1947275304527263234 7918933602410193887 17469390580943203588 4198878080875288359 13335792035064339027 10615229687361740879 15643161317636486025 15652289721520390616 17076153108904401127 17106844715612519210 15037462441746464699 11188435438088306845 18030340034515344594 9510170620768142922 2016923467101873940 3147563092155400538 13142757632545762612 17790895247296680784 10772177810069385650 1125763012202265072 7506474083137412784 9754002701718566407 9588906202691888766 7786289515228171329 11934123037950575711 18316071445726128404 10790193945977903132 2723711100510954005 15757862213972997711 3304489442851302967 15589583043074254024 17726088120314200207 16409028272541597559 13925458587329720481 13784834281781431789 8902170173597934750 39612267514973665 381036102826814790 14745865600123034736 8716724569918422022 262450722669441850 15225990668153632278 2133304862394307854 1428508381628950185 1708847988992765344 7743311648599811022 2572508174151166329 10744569714297181966 9095159039176687479 11281884323957729383 6791670172790994472 8927861825053523277 6200695176837999388 2042851637159123552 3460964540076147816 8716830845185675043 14000945173084579082 17076137421698942594 12815773650989745178 16193322952922659303 10625891096643418502 4601093896528369971 11846503621166300343 15243914771052455683 404911979030929189 7304455427370658927 3214275922227542417 9652020684134146454 12953375285579731180 12214705831665088251 11407532477193300854 17483447919136675558 10092140004777108766 1149048723267530939 5214755305579194942 16139954777692757488 17302059841289673419 8272762558741161243 13009413031935981176 1195842462489354139 15208616722575963066 891119908649297674 13220791297736738522 2655768666507025243 4115628687943754416 6647287118055296031 5609270369564408628 1621456915995949950 17617509283046668707 4382143408478765159 16128469001428723841 1648980310496237401 5689997962243105847 12737007843291537434 17261265374444192867 14534813419784322761 12966512371586938231 15417306856536709961 16969978185691100022 7493991215611886409 7438155809770070639 758182372944397550 14695438435622852902 8024843902172326218 9930583006704714121 12310490759935067615 10412441495995225733 13195581613729384589 13444854910753990260 12856873808569716656 6453904005266741684 6627357627239596806 16188182693012894902 7584195177414367911 13084022204174977211 14667180347047382551 7500812992977993593 16926003479364516261 4942268169087993159 5609596155660807627 16824137612665860831 3163045249329888035 9548166342612846528 18294892441187929826 15353349402357475077 10788387238546851245 686061748204395922 1503130281461011184 9034440863495524946 8418238257858191496 11934807497451532618 16020782373745127356 8588763224045871959 1992207454814690796 4068798471306346377 3592544773044848767 3000866278736156419 3977679875141124529 1013474931276946574 4140893123342357219 12656284216538513853 5763008839386499256 2873173322406557884 15664508982355597898 4398002091802695138 1828281027289000664 4158819445516280854 10770638081993276498 5985883338621524305 3993665873027230720 9851362349523780177 9429854408945838389 5873780530555031569 8765491907808222441 12483699178287461483 2483729033217026326 15174636951618763196 11524232258459430644 5798300013075358757 2348790664592907671 9897945907493193214 3471521174365237646 2048393431317424916 4104976999800832741 8978202276702916998 10100466289904154060 1702395040544575712 14391491044200249546 9926002256954945454 14125057238829251173 14466999804443295953 2538597521083865632 355892029176113038 8980563094291302576 15609435039789192525 5484693212096182648 16855309037251345495 17130581874882621425 13418409809161763643 7223880959701860233 3450733643718019177 6846895832866819327 7124799441456426852 7504085104096708990 3220494483103627780 15440402621088305308 10562005668874451129 3811053758917648 3980521998405675828 15351282708583717230 16689353873389562173 15904916414930491149 12304725006067189158 14252958597875166167 9692332093038388950 2866361409744041847 523713506553989245 12705365863381101676 4780241422905696297 15077414424459906933 8524682247946566255 446744210616392704 12535584421857839800 5205434724390227880 1307970103892983988 16124945055681382094 16961168211792024376 7298815614433155871 3287985670780264433 13621640644030573591 11697268807974684264 2306931249429083593 7368890978822681619 13107867046461247496 2355427992895728773 10932539688168681610 14893553001071284639 9234586923806993168 10129038211283121640 14996281498271414970 17660038894299488541 17263702459490541342 8045695980697071428 65
next_genome_id: 10100
next_species_id: 147
threshold: 6
innovations:
  next_node: 12
  next_innovation: 26
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 9, 20], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 10, 22], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [9, 6, 21], [10, 7, 23], [11, 8, 25]]
  splits: [[2, 6, 9], [3, 7, 10], [3, 8, 11]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.18986669303434822, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5505682866027052, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7887095343940539, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7260363684249358, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4564563225967828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.463225661827749, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3340176938782062, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.4962227687015477, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.37296828008520144, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3537526709977874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.4501307530810364, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.0911060386207803, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7405409463572403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13342545161363756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5172634492670913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18031725941824028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1368964672954596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41994911465092705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0580949589378568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33898054265703026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15373332665433495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10179556322273708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8528166273219049, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20028684745245667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3140923406796213, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41603629631677885, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6888149625633053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9922329141390608, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8194455446102389, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.49780907394836826, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.3497537063657314, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6082107551887791, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.049185611045178684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3530176235019367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0916807423789332, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21618503709283177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.18096174136368542, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.318349628142636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34285594153608806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.82450080982353, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.21137465681745504, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4936104156499908, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.39891277602650327, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7385421317834473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.80732441482111, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.18438655987598385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4432063827671459, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.2547623374786343, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3537526709977874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3955972366129255, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4936104156499908, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3530176235019367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.638166917044312, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21618503709283177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10488204014028105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.12577440162962836, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.16275377711382893, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3537526709977874, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6239548725460143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4936104156499908, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.473817922793479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.990316210655734, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.4321487710332446, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17193584075133025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0546810058362175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25093676018064115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.2160707769996011, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.01005453069905865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5771280918793219, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16887434534682982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5609307822434557, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1685817535547166, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.16888068900899877, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9293957093236382, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.9297030141880345, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13342545161363756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4866414577907471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34743268863147625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7540045327748268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1368964672954596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.155114630569465, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019161144853230727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7620126373644188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33898054265703026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4549320024971829, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.377636444053232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.002789023846605624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4759310579749867, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.3334534940533747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7642411344408122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.868274536203326, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11438475048202579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7003607656801618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10558905792562834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3169666008301262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2024839070602074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6539577863937532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9117405982440125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.014304533479936, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.0821690360928153, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.442182179612898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7642411344408122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7003607656801618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38356999315997564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10558905792562834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3169666008301262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2024839070602074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6539577863937532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6823437931145504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9585033694689852, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.002789023846605624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.425640897038586, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.442182179612898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6222623251923909, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8140725320441586, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21618503709283177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8040011018800854, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.318349628142636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3169666008301262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.10567545795301, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.711175751184666, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3150717242881216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.12059910505964998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5870352920486432, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3457227292030025, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5665682863674082, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7158658050669562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6155845842272714, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7398925022469105, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.11705959703753788, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5715475360485913, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.01005453069905865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16887434534682982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9005824479282323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.029363972795943, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20583015394747456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3715305054595589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5383930025910741, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7606966078538406, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3530176235019367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2866985751158646, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4030000714359284, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9842354974060887, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.21618503709283177, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6204144100738107, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6756769183170392, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.34285594153608806, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.5492347331891057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4815421893370115, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.2234855758362557, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.442182179612898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7642411344408122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5158593306399345, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8068392775845143, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.04715050607529371, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2149512753006093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9572112937372633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5456741569334752, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.1406510595353716, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.175835920969508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9125233242194566, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.473817922793479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.3530176235019367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4866414577907471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.759839631114437, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7868228298525302, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7059809302717706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.318349628142636, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.015115282800386876, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9560927283813359, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3150717242881216, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.002789023846605624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0707611027814479, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5397069661852312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7405409463572403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13342545161363756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2952574975724122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18031725941824028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.00844465647870285, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7540045327748268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.919842778507023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41994911465092705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08408846946436, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33898054265703026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3135316227715418, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1598099976423948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6066859686375412, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25205450177247335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.026707107026554572, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.4343103439037703, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5397069661852312, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9351479826082234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0090652820669144, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4497178042635959, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7018344353498023, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40269312703858146, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0372808349277414, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6677854956394762, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1598099976423948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25205450177247335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.015365796657749842, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.9207619450912032, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13342545161363756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5064224483468973, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18031725941824028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34743268863147625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41994911465092705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.1995313802252378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.953508869135576, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7620126373644188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33898054265703026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7890249848767861, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15373332665433495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.1833997637166593, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10179556322273708, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.377636444053232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3582939130765116, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.6339078364349198, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7405409463572403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0757728365854202, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18031725941824028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.077392038061082, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1368964672954596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33898054265703026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1505487796768001, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.473615467427449, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6526298524744887, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.3153266600474485, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.39620293862582473, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11940936257005356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1769234412103642, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4622197627712055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10488204014028105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4913928930679719, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33898054265703026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3256297849242821, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1598099976423948, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6066859686375412, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.25205450177247335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20028684745245667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4617079969072024, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2108390553720505, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0546810058362175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38356999315997564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1881212704595977, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4079463709312439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6048231103331004, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9560927283813359, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.002789023846605624, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2942564608785578, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0799099741774376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.32647357890299533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18031725941824028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7540045327748268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.8600252037765835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4367952056581058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.600628597846617, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0580949589378568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0846548252622148, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15373332665433495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5392793842923974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16266084810482073, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2742450907340404, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.026306364291078133, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9125233242194566, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.473817922793479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.524056079527576, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17193584075133025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2079583078226936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.38356999315997564, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9865587398604969, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11597914298026579, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.01005453069905865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16887434534682982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.05883668317545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.0998076526195868, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6724747680957469, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9244606916443818, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.473817922793479, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6261734033064257, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13342545161363756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5233893632299733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1565679309518302, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6004123156517654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0546810058362175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5169215613130422, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2851789197530596, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7620126373644188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33898054265703026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15373332665433495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2756774662608672, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.377636444053232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.026584058612100198, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8490175544089359, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.466363954438365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7405409463572403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.42673353554987187, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.076777276573886, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4658437637124782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0580949589378568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7620126373644188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33898054265703026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2550033109006312, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4549320024971829, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.377636444053232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1978368444212548, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.4494535809228166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4708889906768128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.05414745107983335, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.7475497152374806, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.087528359032464, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.4601909424634219, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3715305054595589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.972069013670465, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7642411344408122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6647377775971235, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11438475048202579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7003607656801618, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10558905792562834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6929823361199701, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7272216655554562, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.01005453069905865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.07234584146115847, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.6080777070080586, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.014304533479936, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1375508882885836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7642411344408122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.13602523594262028, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.850180555396691, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2149512753006093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3169666008301262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2024839070602074, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6539577863937532, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16887434534682982, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.217168476040632, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.175835920969508, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9125233242194566, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.466363954438365, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7405409463572403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13342545161363756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5233893632299733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4943470908107579, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.34743268863147625, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7540045327748268, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1368964672954596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41994911465092705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019161144853230727, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0580949589378568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7620126373644188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33898054265703026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.22005519546539876, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4303619475677487, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11780078966422841, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.21117157612649093, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.377636444053232, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20028684745245667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1978368444212548, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -4.086364955768751e-05, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17193584075133025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8265456794199837, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8033624155716692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9572112937372633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.24687854973009415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4707869133589337, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.2639561868169902, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.12404977401707125, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.05883668317545, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.38383612331692374, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.20583015394747456, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9244606916443818, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8097397094358827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3207981550402852, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41994911465092705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24025484436588618, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0580949589378568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7620126373644188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.21897110348569165, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15373332665433495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0530694232445752, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9991707762119035, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.27764592684380696, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3866494306134565, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8051487489023623, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8020367007728995, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6384409151656605, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4866414577907471, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.30691435799628836, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0546810058362175, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7981820943931156, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.37783472193730105, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3169666008301262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7792974910302265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.483776831474168, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2635633659162648, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.7405409463572403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5233893632299733, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7521917181051911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8824343818841147, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.41994911465092705, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8110110895508735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0580949589378568, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.15373332665433495, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.25384863866917273, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.2982925940120154, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.1978368444212548, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.6250093040385343, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3042473204492988, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7642411344408122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.11438475048202579, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4323513761843434, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.23896130864675652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.10558905792562834, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3169666008301262, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0777383343325833, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.4783585535951274, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.33898054265703026, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8768109092495543, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.304437719696074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.20028684745245667, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7952541401892625, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.051622749099986716, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7385421317834473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.0005387611972877959, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9371917271949971, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6636145782919739, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4172119046523749, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.6516528944611694, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144304720126585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11436195993057252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13615250534830137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8483950862784102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5510987028536367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7263541723742555, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007444768319981643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21642495073724133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604340679844813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8202550608693068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6188930451507986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5966866755768137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3468718758014335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10408595546324467, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144304720126585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.015057442322679693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5579780860214014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20649850057664199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8049689827539726, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6890527906244744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3689806724546703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.25825154204406076, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.78772879968762, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007444768319981643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21642495073724133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3507263035111392, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8202550608693068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.18434302723933, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5966866755768137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2079058579317588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10408595546324467, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144304720126585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5002238205932152, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.015057442322679693, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8114415345854442, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6890527906244744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3689806724546703, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.2891274880605661, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3836898225402856, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.45309062074423934, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.07501666406829788, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0820254248723065, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.0986322367266137, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4364648372952691, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.10877347879486332, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1928509588626475, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3655478499095188, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144304720126585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6722188863316984, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11436195993057252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2975733419407476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2818221778367564, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8204243782198866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5510987028536367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7263541723742555, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5389886974676091, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.756604369976857, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7580382777437076, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7987002474067246, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0915133858214308, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5966866755768137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.166741558915513, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10408595546324467, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7592807089921638, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.426902606770232, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.426406861586172, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5579780860214014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07890095197562552, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.3332498065318247, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.471765652023228, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8204243782198866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5775315348589691, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.132846873105378, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7469403465339703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.5078927054049774, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604340679844813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8202550608693068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.664742922460599, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.8399417204232194, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5966866755768137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6203501921576735, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10408595546324467, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144304720126585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4888536061211363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11436195993057252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5579780860214014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.33078351003268924, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.576991730607568, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5749065204087893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8204243782198866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6203849503745753, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2041972359672863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7469403465339703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21642495073724133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604340679844813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9654762628325326, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0915133858214308, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5966866755768137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7862886848080322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03023061310990048, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144304720126585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.33460891579223506, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5579780860214014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20649850057664199, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13615250534830137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1799711889622055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5511132181864986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.682095521800759, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.2759483545583096, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21642495073724133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604340679844813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8202550608693068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3253448936273102, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7142858630975035, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.3468718758014335, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1028161607674232, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3970010595435522, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144304720126585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.37535738606097535, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11436195993057252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8696613107641166, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.69789609344275, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5101581775110706, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5510987028536367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0846266410233607, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.4440012952224964, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8466737876724499, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.26267346170541617, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8202550608693068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.4792283541747913, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.9980048306731697, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.91647137866144, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4448990540399933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10408595546324467, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5050644640692237, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5298762163923075, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08599942313476974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.325208110050431, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2442681220217121, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8483950862784102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.049361943369493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5510987028536367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5129854542884082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007444768319981643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14404569801556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604340679844813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8202550608693068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6188930451507986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5966866755768137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4448990540399933, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10408595546324467, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.41219883208715435, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6825818135550499, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.08599942313476974, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.25544256602071086, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8483950862784102, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12844856800931392, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6665232221874879, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.5129854542884082, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007444768319981643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21642495073724133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604340679844813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8202550608693068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.685327092105489, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6188930451507986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5966866755768137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9995479901069761, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.03067132651974283, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144304720126585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11436195993057252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13615250534830137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6149025331913021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8204243782198866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5510987028536367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.922732778336978, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8197510619909965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21642495073724133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.018131557968352, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8202550608693068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6188930451507986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8700626108801433, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7862886848080322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14361939276245536, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144304720126585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4510243766537916, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.11436195993057252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2643950338768685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5767157593899491, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13615250534830137, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.1799711889622055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8204243782198866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.08225118741556, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.7263541723742555, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.1991793021125179, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.764815023951676, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9212104763326818, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8202550608693068, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6188930451507986, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.613338154050717, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1119717638549576, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7677101148624546, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5456067361932297, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.17144304720126585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4888536061211363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.691046942252465, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.17686712443964936, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.178288368220398, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2975733419407476, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5749065204087893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8204243782198866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5510987028536367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2041972359672863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.12947721082292674, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.24555590056504747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604340679844813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1570879006950394, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.0915133858214308, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5966866755768137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.7862886848080322, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3620732273563512, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03023061310990048, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.39346516993876224, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7522682265359093, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4312056825194721, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.893893470151161, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8323390485437703, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.3871223675794115, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0745658478666997, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.007444768319981643, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8661894977249265, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604340679844813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0058909875482693, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.6114745359849847, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.8195273067446043, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.411809659893871, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3385107648406281, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02590869589521258, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4888536061211363, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8727805152431514, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5579780860214014, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.11408651242092949, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4152914171797299, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5749065204087893, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.8204243782198866, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5510987028536367, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2041972359672863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.7469403465339703, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.21642495073724133, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9604340679844813, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48633568006860434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.903747408992648, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.5966866755768137, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9062320528156436, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.748665765427236, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.03023061310990048, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.22666592809557307, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27581740105151564, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3406152444494435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.29010575627202756, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.03543162139349976, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7473240748134278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7510729408401072, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.615497435321983, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5274232500409703, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.8779768928520665, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.38882271181952266, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.539948475445112, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.309024428578928, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18830136318852508, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.847972681392547, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.3093974325467872, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.21203345193995204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2702018706815905, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10368353156344129, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6755163879581486, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4072542871748932, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.16010593005789664, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5433815540922764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.266168500743186, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3418272360167687, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.6449036242341974, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8889425424190731, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9626724475954084, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.11611688822532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.495281703578646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.03656918437826706, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.9381405574488103, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.69179152244906, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9206806842621522, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4328721155264021, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1813978760173485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9927363851051392, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0208468434390221, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9939606981951632, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -2.227409423031316, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.55947835766524, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.40394907132334745, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.8168609001750036, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.017307652212509295, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.518118565623864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.25676316715763353, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6067752135271881, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4477735513614733, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.3526626566435922, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.318105166635589, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.5976422885977484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3396367014833443, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18960902321595025, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.471933444063692, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06514446569934174, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5591586749021707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.213254143018883, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4907138758894938, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.669149137054083, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06849030882759993, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2685751798297396, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5196470656523879, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.8314000773522834, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.1664790572691466, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.4384246759373035, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.8497745322178574, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9210400452702081, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.13602286779717, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.126223924437289, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2479102664031947, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.4268266475744125, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5386640917310948, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.1108800260386547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5211161567792466, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.07676812111775178, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.11280302788098283, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.900812584369552, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9389188960214806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6564870575257793, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2531453810560873, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3996326204392252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4246916736042776, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3864660855024973, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0956825673416377, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2210759510738887, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.4316179791385095, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5055723985384173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.3933056021754253, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0687179310387958, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.015238432415775383, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5676677056266882, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5417232630629165, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27206800299270484, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.522716281482662, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0541590773385683, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.35578439972700016, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3657443603556201, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.0028370557840343, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.6370974623015524, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.0745184307053632, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08666529993021432, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8598412381513607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.5661796753398323, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3354535689562699, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4136395991987356, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.809976393844735, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.784058428035575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.571369769483697, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7668365068749239, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.06009177091153678, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.963830628673185, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.065025547527004, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7374507159467031, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.724797874603454, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6138117640557987, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.2159803878083092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.02152755761686, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.1809901753206839, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.788687083812612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.207941934363598, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.599007592913785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5504597926840765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.886157541622296, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8845515527284853, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9363860070867864, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5133054588927902, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.8782897276127315, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4564535818549098, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0851660555602398, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9313081849770773, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.2748040888630916, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.5757371378396106, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.030276135698558, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.012695284580064442, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.2932131705905017, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.31250978747201585, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.3313458231137174, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.3152930038596369, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1572907198266753, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32267063180432043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.279787713523865, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.20044669326885056, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.33972522593136145, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7541171040275301, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0336978807599089, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0631046281143006, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2832667596032087, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8667477668441779, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.6046832644152205, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6445995274512708, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.18284131471868026, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6133375764281033, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13815674082285767, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7959185897019031, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.0370233228356054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0461875892129422, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2316061902610558, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.0492283846081277, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.022926412333948765, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.7764810450070265, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4931393243924997, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4497501006914038, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3071546789177717, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.1562028554610557, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.7500348217998902, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7354324015636045, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4126444974036487, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.2407713055564367, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.5329301409970701, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.292002228698307, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6221036405835143, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0140555383998382, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8293415351499547, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.903869039311525, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5673964989818733, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.99322609944262, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1569309345668575, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1929387922910244, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.7682514220896901, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7973334743388276, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 3.1769453608290807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.4453069309869999, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6078447822327677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6060318658396936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4489252383464681, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.14490403692467685, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1521220211505931, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.7504437111452273, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.10099305738233477, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9942600662036076, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.851836177442934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5334876716728312, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.3869877950812453, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6714733134406031, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2749084825977324, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2430426228517055, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5998603721228923, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.36548658927687394, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.266768496356505, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.161779136388815, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.046805146751000226, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.39185676168029393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.18788983974914064, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9325152707412607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.9158810262819794, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.21914129295150386, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4242464981362597, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06398663997223604, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.591131574577944, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7169093982838494, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.7755032128080978, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21010500323889197, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0032400997058166, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3380873829728501, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.6593273613376485, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.9311828333064014, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.01541749256984426, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4796981142322746, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9940523045648193, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.3437361265625634, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9552916265825119, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 2.6952409139334144, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.1782894071729961, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5882529378934468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.226452622292014, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5824566337696564, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.571389045289235, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.325314889160031, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1747570847767972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.354892635736481, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.1239509534317843, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.582652425771954, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9010687249339938, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2597556165871016, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.821319233398112, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3420300548067354, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.9093595230090508, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.019337196473686702, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.38692647049529383, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2680835088147784, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.8345197964268625, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1501776919648295, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9556690024895496, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.5055078951706142, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0180099067062753, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9847437561261323, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.17884931101448873, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 4.150199647803269, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.5216452892930805, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.020647807407102, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4571163922366237, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7902707651806278, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5898850502427195, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4948042804815867, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.3049005829847864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5058646662865751, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5873154032814594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3052164928832477, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.1100632844177247, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.0724664146986242, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2941328443505264, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.047012391795182795, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8738601820188102, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.067175635177931, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2849755190224048, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.734456351025197, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.1130329471587066, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.698547174557926, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1332188903311828, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4093927283641031, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0069879943229763, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.081373967533786, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.0160219920383442, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8143482966841938, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.2687033936659609, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5628757662816729, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.9565789568053, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -3.01302789013012, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.1232757846412977, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4110895914228578, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.5490818361318306, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.12138423269884843, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.4167811493828992, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4625382248842864, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8340566400433549, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.786613457720325, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.4624658012212417, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.09412165728079613, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.719312196685915, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7556666591258444, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39758729665758596, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.5685688294533353, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.4966698845431397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 3.6307847312368837, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8119302373417716, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
species:
  - id: 53
    best_fitness: 25.600830090678237
    last_improved: 61
    created: 30
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10026, 10027, 10028, 10030, 10031, 10032, 10033, 10034, 10035]
    representative:
      id: 9934
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2963842145896978, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7678536287590055, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.29832004159789893, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6615134130553635, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.571469297192893, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5248988376865947, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.8201769957259968, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6761599966391678, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.6857328455712602, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.17401153317711252, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.9878763256004299, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.5686757165678793, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8037117346694591, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.6077799384425768, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 2.402348907357739, enabled: true}
  - id: 103
    best_fitness: 13.117741834324187
    last_improved: 96
    created: 68
    members: [10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10058, 10059, 10060, 10061, 10062, 10063, 10064, 10065, 10067, 10068, 10069, 10070, 10071, 10072, 10073, 10074, 10075, 10076, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10092, 10093, 10094, 10095, 10096, 10097, 10098]
    representative:
      id: 9968
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: gaussian}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.19206824454367216, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.5002238205932152, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.015057442322679693, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.09170106813460444, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.038208807183336635, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.3689806724546703, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.25825154204406076, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.3836898225402856, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.08932503754507777, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.07501666406829788, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0820254248723065, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.053907882871922, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.6949331260042224, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.836684402057997, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.9578971169036365, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
  - id: 145
    best_fitness: 0
    last_improved: 99
    created: 99
    members: [10029]
    representative:
      id: 9940
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sigmoid}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.568866463350707, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.1605717602833232, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.39390094212806764, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.5233893632299733, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.34365590613190894, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.16955110520558048, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2448744041906088, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.45039332652285896, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5314531500190163, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.2225431908095813, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8689207996023391, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4835817007383694, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.044397949225546546, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.8921621505807535, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.5887637171259559, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8993853912835675, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.02553569070887063, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.630590695448859, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.3981604187258937, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.1978368444212548, enabled: true}
  - id: 146
    best_fitness: 6.222090909088931
    last_improved: 99
    created: 99
    members: [10057, 10066, 10077, 10091, 10099]
    representative:
      id: 9949
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.6732707869355641, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.7352607159368036, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.16682436115381624, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.966023179946677, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0276040026659075, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.7882754951484252, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 1.6593789276183988, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.4340004804222886, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2931377332141247, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.5661375230303594, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.680930457911066, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.36818540809955236, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.0573431442505772, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0143709845141817, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.1941579711836623, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 3.3706858625873357, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.6085675269035247, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.2967425820203813, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2948019874614114, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.406515183460368, enabled: true}
champion:
  fitness: 25.600830090678237
  generation: 61
  genome:
    id: 6111
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1303850699566047, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.607256196843807, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5231454784802307, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.056948499078034454, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.956259938104207, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5360866546605935, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4270962895179164, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.1613163272373077, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11357910368918689, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8497956468695916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0224080726240783, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7693875895929962, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3401160516730122, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6662867157583288, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.20476820390122624, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.1050464227685137, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.776157824354573, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.49816076806552845, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.028454710773806333, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.929236432676302, enabled: true}
history:
  - [0, 1.5829190745593527, 0.020613110793537993, 0.1640704936804637, 0, 92, 3, 6, 20, 0]
  - [1, 5.8112413615221605, 0.13418709145807484, 0.7192189653352703, 0, 155, 3, 6, 20, 0]
  - [2, 5.8112413615221605, 0.08604997421829168, 0.6350209156947311, 0, 200, 5, 6, 20, 0]
  - [3, 8.279027601655223, 0.4277630867565997, 1.3703127070745362, 0, 386, 4, 6, 20, 0]
  - [4, 8.279027601655223, 0.3961195090622588, 1.298933805769517, 0, 400, 3, 6, 20, 0]
  - [5, 9.135990433478954, 0.5859375583930047, 1.7132027914052481, 0, 549, 5, 6, 20, 0]
  - [6, 9.135990433478954, 0.6136726272964785, 1.541316308676059, 0, 600, 9, 6, 20, 0]
  - [7, 9.135990433478954, 0.863858822910272, 1.8003433682987942, 0, 700, 8, 6, 20, 0]
  - [8, 9.135990433478954, 0.7608357425562615, 1.557482254834333, 0, 800, 4, 6, 20, 0]
  - [9, 9.135990433478954, 0.8563565090797711, 1.843848007722682, 0, 940, 5, 6, 20, 0]
  - [10, 7.832572213916883, 1.096818756515793, 2.014422653544309, 0, 1032, 5, 6, 20, 0]
  - [11, 8.003990829684636, 1.066986833336568, 1.8491010539467247, 0, 1198, 5, 6, 20, 0]
  - [12, 8.690087814588804, 0.8793703574993308, 1.6290109693689476, 0, 1270, 7, 6, 20, 0]
  - [13, 9.335572566796099, 1.5149982145225462, 2.435039729131698, 0, 1359, 8, 6, 20, 0]
  - [14, 9.692155264325304, 1.2557991560949073, 2.3546742643149097, 0, 1482, 6, 6, 20, 0]
  - [15, 9.816281520700974, 1.0045638715828253, 2.127711965114529, 0, 1536, 8, 6, 20, 0]
  - [16, 11.810386138131632, 0.9263865870505384, 2.0291527017031874, 0, 1646, 10, 6, 20, 0]
  - [17, 11.810386138131632, 0.965831468172152, 2.0654475727426513, 0, 1700, 5, 6, 20, 0]
  - [18, 13.501697544778375, 1.15118294015601, 2.464117142237861, 0, 1877, 7, 6, 20, 0]
  - [19, 13.501697544778375, 1.2719468967756435, 2.3032258753784207, 0, 1904, 8, 6, 20, 0]
  - [20, 13.83133021801386, 1.6505220310327136, 2.9419866406527992, 0, 2022, 7, 6, 20, 0]
  - [21, 13.83133021801386, 1.336498550846129, 2.8386692386073107, 0, 2108, 6, 6, 20, 0]
  - [22, 13.83133021801386, 1.1472239512793165, 2.4660958341905563, 0, 2267, 6, 6, 20, 0]
  - [23, 13.83133021801386, 1.3634033313585459, 2.3770057955013475, 0, 2355, 8, 6, 20, 0]
  - [24, 13.83133021801386, 1.329906257083921, 2.49129612173826, 0, 2436, 9, 6, 20, 0]
  - [25, 13.83133021801386, 2.0715359940621783, 3.373568883487182, 0, 2542, 8, 6, 20, 0]
  - [26, 16.062158597122696, 1.8188860208815678, 3.3674124774019716, 0, 2691, 8, 6, 20, 0]
  - [27, 16.062158597122696, 1.907777830399877, 3.3681205840219226, 0, 2711, 9, 6, 20, 0]
  - [28, 16.062158597122696, 1.8034074695112279, 3.288710631295189, 0, 2809, 8, 6, 20, 0]
  - [29, 16.062158597122696, 1.925552488935389, 3.826978603763931, 0, 2912, 7, 6, 20.01, 0.01]
  - [30, 16.062158597122696, 2.5788968153800056, 4.2054599557047485, 0, 3035, 6, 6, 20, 0]
  - [31, 16.062158597122696, 2.5770856644548035, 4.317861098194715, 0, 3126, 6, 6, 20, 0]
  - [32, 16.062158597122696, 1.9165999231378268, 3.5814565166204453, 0, 3218, 7, 6, 20, 0]
  - [33, 16.062158597122696, 1.7471384735210542, 3.5372608788527398, 0, 3321, 6, 6, 20, 0]
  - [34, 16.062158597122696, 1.8546508873222078, 3.808834997748965, 0, 3414, 5, 6, 20, 0]
  - [35, 18.295809704160995, 2.4656227116623204, 4.2017084207476705, 0, 3591, 5, 6, 20, 0]
  - [36, 18.295809704160995, 2.4325867215922816, 4.649090343163189, 0, 3666, 5, 6, 20, 0]
  - [37, 18.295809704160995, 2.411764286801999, 4.460249557787346, 0, 3774, 7, 6, 20, 0]
  - [38, 21.90175847210796, 2.2955860734923137, 4.64730526858902, 0, 3840, 8, 6, 20, 0]
  - [39, 21.90175847210796, 1.8956140056450783, 4.266567077348777, 0, 3914, 5, 6, 20, 0]
  - [40, 21.90175847210796, 2.05805349061101, 4.2062633933132005, 0, 4028, 8, 6, 20, 0]
  - [41, 21.90175847210796, 2.4646816240348532, 4.609008537762096, 0, 4119, 6, 6, 20, 0]
  - [42, 21.90175847210796, 1.9792694989911082, 4.276831410624904, 0, 4209, 7, 6, 20, 0]
  - [43, 21.90175847210796, 2.145792706710992, 4.248532976065433, 0, 4330, 7, 6, 20, 0]
  - [44, 21.90175847210796, 2.948361425438211, 4.721693650933933, 0, 4413, 6, 6, 20, 0]
  - [45, 21.90175847210796, 2.3430693620774825, 4.659279564702606, 0, 4523, 8, 6, 20, 0]
  - [46, 21.90175847210796, 2.633771279832668, 4.8637370078582345, 0, 4609, 5, 6, 20, 0]
  - [47, 21.90175847210796, 2.0366379318805756, 4.268178630802662, 0, 4719, 5, 6, 20, 0]
  - [48, 21.90175847210796, 1.444873436488186, 3.629791442234556, 0, 4832, 4, 6, 20, 0]
  - [49, 21.90175847210796, 1.4529471796595963, 3.7336017486215884, 0, 4914, 6, 6, 20, 0]
  - [50, 21.90175847210796, 1.5753675975070323, 3.6768742306168742, 0, 5021, 8, 6, 20, 0]
  - [51, 21.90175847210796, 1.3903752023483684, 3.5057924072819526, 0, 5114, 9, 6, 20, 0]
  - [52, 21.90175847210796, 2.454497793827729, 5.071745217665786, 0, 5215, 8, 6, 20, 0]
  - [53, 21.90175847210796, 1.7240093955468054, 4.233332284301146, 0, 5317, 7, 6, 20, 0]
  - [54, 21.90175847210796, 1.6353698851860974, 3.930635943998198, 0, 5456, 4, 6, 20, 0]
  - [55, 21.90175847210796, 1.9459151004491866, 4.448624380394959, 0, 5515, 5, 6, 20, 0]
  - [56, 23.435633218658424, 2.1906970002863324, 4.6969527524007955, 0, 5661, 5, 6, 20, 0]
  - [57, 23.748384365728235, 2.3247534268305317, 5.140523757821077, 0, 5737, 6, 6, 20, 0]
  - [58, 23.748384365728235, 2.494722741399683, 4.813864931796785, 0, 5819, 2, 6, 20, 0]
  - [59, 23.748384365728235, 1.7915143315024136, 4.411231026259906, 0, 5900, 3, 6, 20, 0]
  - [60, 23.748384365728235, 1.6187453808867398, 3.648141163534973, 0, 6040, 5, 6, 20, 0]
  - [61, 25.600830090678237, 1.8089042453132707, 4.108662512297822, 0, 6111, 6, 6, 20, 0]
  - [62, 25.600830090678237, 1.5959228240990513, 4.601773185026526, 0, 6200, 7, 6, 20, 0]
  - [63, 25.600830090678237, 2.073814486918639, 4.993103428855401, 0, 6300, 9, 6, 20, 0]
  - [64, 25.600830090678237, 1.8458235597414971, 4.644447104425636, 0, 6400, 6, 6, 20, 0]
  - [65, 25.600830090678237, 1.0197702475605048, 2.9937395470242456, 0, 6500, 6, 6, 20, 0]
  - [66, 25.600830090678237, 1.1280966931582859, 3.3233266619899116, 0, 6600, 9, 6, 20, 0]
  - [67, 25.600830090678237, 1.9448824741381052, 4.0503572324499295, 0, 6700, 6, 6, 20, 0]
  - [68, 25.600830090678237, 1.7553372626362362, 4.313714440340117, 0, 6800, 5, 6, 20, 0]
  - [69, 25.600830090678237, 1.443662977459149, 3.44884389882313, 0, 6900, 5, 6, 20, 0]
  - [70, 25.600830090678237, 1.7293846913620743, 3.8081992476526474, 0, 7000, 6, 6, 20, 0]
  - [71, 25.600830090678237, 1.636324048539513, 3.695591121605568, 0, 7100, 5, 6, 20, 0]
  - [72, 25.600830090678237, 1.2119204634338372, 3.416832616853534, 0, 7200, 6, 6, 20.01, 0.01]
  - [73, 25.600830090678237, 2.024342108830218, 3.967153953600631, 0, 7300, 7, 6, 20, 0]
  - [74, 25.600830090678237, 2.070486424932993, 4.51437039519453, 0, 7400, 6, 6, 20, 0]
  - [75, 25.600830090678237, 2.066738777304937, 4.317138229264455, 0, 7500, 6, 6, 20, 0]
  - [76, 25.600830090678237, 2.2927433431140294, 5.061296357252797, 0, 7600, 8, 6, 20, 0]
  - [77, 25.600830090678237, 2.212394613236947, 4.497830333784547, 0, 7700, 4, 6, 20, 0]
  - [78, 25.600830090678237, 1.5654492899170032, 3.4565278880988686, 0, 7800, 8, 6, 20, 0]
  - [79, 25.600830090678237, 1.7192886092424744, 3.5941177680457406, 0, 7900, 5, 6, 20, 0]
  - [80, 25.600830090678237, 2.0755252416602854, 3.722071198877099, 0, 8000, 5, 6, 20, 0]
  - [81, 25.600830090678237, 1.5258848990311433, 3.561008308653248, 0, 8100, 4, 6, 20, 0]
  - [82, 25.600830090678237, 2.0369367603566007, 4.326747972947631, 0, 8200, 4, 6, 20, 0]
  - [83, 25.600830090678237, 1.6115238282736082, 3.6591212973790763, 0, 8300, 5, 6, 20, 0]
  - [84, 25.600830090678237, 1.7117578171254768, 3.8704073662325964, 0, 8400, 5, 6, 20, 0]
  - [85, 25.600830090678237, 2.14067770091187, 4.14122041690709, 0, 8500, 7, 6, 20, 0]
  - [86, 25.600830090678237, 1.5024399667352768, 4.165850817715525, 0, 8600, 6, 6, 20, 0]
  - [87, 25.600830090678237, 2.2412453671002224, 4.884398547230164, 0, 8700, 4, 6, 20, 0]
  - [88, 25.600830090678237, 2.0250655941255853, 4.268733860620963, 0, 8800, 4, 6, 20, 0]
  - [89, 25.600830090678237, 2.2162759502222698, 4.699150795113636, 0, 8900, 4, 6, 20, 0]
  - [90, 25.600830090678237, 1.8465282984661122, 4.318581505674507, 0, 9000, 6, 6, 20.01, 0.01]
  - [91, 25.600830090678237, 1.9276148357601135, 4.76918401107012, 0, 9100, 5, 6, 20, 0]
  - [92, 25.600830090678237, 2.2829216603372027, 4.739757988254868, 0, 9200, 5, 6, 20, 0]
  - [93, 25.600830090678237, 2.0947497739730023, 4.106828281932172, 0, 9300, 6, 6, 20, 0]
  - [94, 25.600830090678237, 2.5151663661634522, 5.018256387330819, 0, 9400, 7, 6, 20, 0]
  - [95, 25.600830090678237, 2.681168423930993, 5.246159519661559, 0, 9500, 5, 6, 20, 0]
  - [96, 25.600830090678237, 3.593363150601961, 5.996116630874932, 0, 9600, 6, 6, 20, 0]
  - [97, 25.600830090678237, 3.0496881547938575, 5.242888202826514, 0, 9723, 3, 6, 20, 0]
  - [98, 25.600830090678237, 3.0074120403472655, 6.162926457100198, 0, 9800, 2, 6, 20, 0]
  - [99, 25.600830090678237, 3.192970186791362, 5.93237987260295, 0, 9900, 4, 6, 20, 0]
# checksum 5470b9b9bf6cb931
