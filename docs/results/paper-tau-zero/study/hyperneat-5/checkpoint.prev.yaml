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

rng: 11504249815012788329 15446333553896482543 13666200196550412371 10598420127325284110 1705088227169365827 6653420580481277939 3623402790997668923 683573738715756772 14412233872283727352 2079956946610123233 13745822355498806118 3532206282741275915 8425690993913998464 9802619825806077634 9681590052978931216 6512762321026685729 1061322399823557423 15472726741652449812 6378230874020410158 16821802585649897232 4859917902559484720 5447318336661341273 15554558460647374398 6335596312529144942 10055691449128379114 9383902631470022142 10468885117330928398 16229592685573872555 14198830924394860397 18391416548333546863 9262468329799716793 1074546820662857210 11313585564354544910 125370775780556164 836879806749081858 15544019235425106888 5814160963695992896 17425837968533459775 1726692111999923268 4837819136692123596 17320865200619913695 1180030315817555337 5420286554412012812 665642445417778730 16032985285668751899 11033827316334403966 12075431208237230993 16997639635944012983 13387602933288112233 14989410716944667095 9489347251209419807 9799950844218483675 13340899648671722673 5060419701565380107 3599646352997518260 5788487438198233295 11069278957441744659 15326692083708629479 9644838916510776640 3074481061617783575 1472346440854352072 14716334806955139594 10915969535957466479 12618806659548005998 1718410072728227848 451401936467631719 10728406745315668574 3377793193883664470 2127090694183736516 8340701891825654883 7643601306297349397 6137885714427855671 7749293005903405630 3466238784164357791 16276553461234864130 3782328324966538748 9106348071479753109 15434220825216196595 9649822429253436106 9684321033777480839 16533695423808803751 16939571338631830638 7746183196141945693 1042909884375058136 260765065912709918 9463690494506575958 14102027954516307329 17410257519179413753 17800180481497104637 12296382454864495579 2427204470036709141 7017991565660987631 9888187359752313428 14123486608775399626 11867726386948011329 5990936062737730847 12301534471073914838 3571579523437184054 6443423687094371668 7411325198201764114 1634279387622423915 2755458880531165575 17588849135554198616 17637611645677669165 13255416949913989595 12271347487002003403 10912335941826992153 17774652997297924971 15498997767734571610 15013253636800865166 1715577037170470006 4732425806069276747 9857898088759037298 13382775147321755221 14030748447312193215 3838499967922032247 16018451261984778994 249014814326246241 12950378626982389639 92077005826101862 335328923532090037 6379225572458239427 17258201134868258475 7001103474714361232 1630219186780021833 6246966472117939482 7076417470297943187 5006240072071884724 17040635949639708969 14587188012902491146 13777408504649999699 6685393330539629393 15579603782620112059 14478520498181764128 4972245351208994696 7395589160234265413 9151258414809791246 12565243513027507139 10650664193936133993 4921277587507464490 11963979544814599532 16183591151808379781 7076333767452183051 16173742056185477923 9647057350728439875 6473708773692053405 10425797892971065244 1562595999454143905 378598490107826943 4075956350122981799 7365530120824204474 14047537032612697953 9279364298371672047 14727773166872476913 9540687746924437242 4185417747851475507 1326900274991100446 13499664842134271981 6209472333485210072 2929215854061892505 13202833634548661453 8205998068688217223 1471984354088907871 16274086589372530494 5733316840325587986 3132082075227829013 4182337718903853561 8086453619385193358 9730967280668517925 9978109950852437431 15808160076036538200 5430838879364423425 5212642387446945215 15678616578443198344 4892121270673623196 5807686627840264048 15237708416332497927 2527862886840764369 3728783909828173243 12714130613063924765 16796751809979326247 17671067200403870710 14799490611455706289 11693675805833895938 10439254522849173001 18090656159152265612 4277263086984103929 2735868846561517073 14126662159903801657 5386969691115122521 15622393235960559909 130461699417025955 12057334104599838748 17771306999272586520 12452929074975213709 5509346509654234206 7639830501300444968 2676431708093305361 2457038646456931382 18234970444322335741 8121674894459709801 10875840877071915536 3281256760433705425 6453033167535094801 9347601313806312128 7599293142851771671 12327758136134368522 2832683014889940057 11235597199575293497 8763004330100928112 16992702588244951820 14623698712735562924 17670141101353435319 1883032569229410881 5889278710711971158 17431150720741431855 6623674250065327359 7161233409880493293 13852592455959519497 12655946302779983903 15780938704390133353 10303832218743963984 15391116889695377316 10671656072098293135 13161291459823139007 14064608172287685941 593539380781773428 7772013968938627421 13699803749592573736 14794587564826016062 6003273233343274972 8988232412034242377 696410303707913347 6564308718589190133 6154687544031450783 2025840654684500405 11623658034256849153 10615938145987261883 9739019915639252206 12418226636169776050 15766832293834431324 4303137983475190367 8525793277641728466 2518367987303828299 13700629555291147942 9219706962690979763 15708647560843621124 18296707609684469062 17033411431596056654 6526430137139594089 13833029770750083440 10696821821967848669 8620346116780024398 4752084906439734736 1244997961231267953 13019036497666814247 6353754899737235431 14034096617708526225 1885327628659609963 965028996925413953 8320621203679135012 13030875875961625072 12889456629693167735 9262745385873959784 1345746156851163511 869766526317962121 7745964281146097922 11490027052591766583 6789818936415204693 13111964371039971059 16919970486570467892 8946470953396581317 12190219520670211103 16193183688492739145 15451319747053370795 12475868905561074695 5351170090091502149 10369965308553345709 2883424911493065363 8058244191453368672 5121943891467750582 4405792830064626697 3631087535974439294 12135981559799151607 15708997113971553062 16408228176629322603 16475377250426036882 11938168038752382302 6001549579874029941 13921793083804845426 1205570958061273440 9926982916664605115 14024096597899142945 3556375939367755394 23732626868957298 14097686537907986893 2228264890709568318 18139039532144762932 10476557718101179749 7232314077225335165 15106108662673649603 11929763578334740741 17030534286659764994 4934997778047928338 9465952635861873890 10376267256457268599 14029985501760236010 16001934649613341764 13917866742855553883 4482968932121222052 18226057972931685373 10184057109494302702 210
next_genome_id: 10000
next_species_id: 31
threshold: 6
innovations:
  next_node: 12
  next_innovation: 20
  connections: [[0, 5, 0], [0, 6, 5], [0, 10, 16], [1, 5, 1], [1, 6, 6], [1, 8, 12], [2, 5, 2], [2, 6, 7], [2, 9, 14], [2, 11, 18], [3, 5, 3], [3, 6, 8], [3, 7, 10], [4, 5, 4], [4, 6, 9], [7, 6, 11], [8, 6, 13], [9, 6, 15], [10, 5, 17], [11, 5, 19]]
  splits: [[0, 5, 10], [1, 6, 8], [2, 5, 11], [2, 6, 9], [3, 6, 7]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32567718950199537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9609268886746714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8689655865579691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.327444548086128, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8836131849658247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.841165090048986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.942306441932056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7625966185462781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3876603021632055, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3526551644326301, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.8112647002242146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5155471776402241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7750761373527559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.24244325536407585, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.2951021720084297, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.39688002251993, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7625966185462781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8779430444489913, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.260657851062641, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32567718950199537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.721106506719559, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3167036567450981, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8523869962312935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.276135218423067, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3245878546282433, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2736118847565501, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8907999507450536, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9609268886746714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5155471776402241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8689655865579691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.241490742417264, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.054231900699766, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.10766475010181109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32567718950199537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.4622518444315684, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.2528992489322253, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5473413059317975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.988318398536425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.711252253215211, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9828406327912806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.810486500525431, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.7094192013128677, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.302818502155796, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4889926176883994, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.1856597519120955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.4280059970626295, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7211777923393516, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.222032789181136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.074745038278767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.140745100307274, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.596703603142792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.33342872266233825, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5207009258978639, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.04183499135199176, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.074745038278767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.216257355078262, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0665695640814954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9964731456587024, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.942306441932056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.6533335282495902, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4126805952611579, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.0377093307313827, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5541123545310809, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.39927788421349697, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.49884274731185885, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.9828406327912806, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.810486500525431, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0013803420927276377, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7135165547648035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1463310492473433, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.5657855057262786, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.32567718950199537, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.322155191119252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8492637406714254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16611600071188926, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.068849301592419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.361303327221747, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9713166533630182, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.2558879980161291, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.563659443668869, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8726618851438126, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7750761373527559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.068849301592419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7569954661090355, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.620900976675502, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.0435343450297514, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5155471776402241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7750761373527559, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5000357370611066, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.596703603142792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5659739716845724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9609268886746714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3790093597663128, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7135165547648035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.5502832104397246, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.222032789181136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.074745038278767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1899491345865272, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.24858873044640145, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6612233144724897, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5161142054319408, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9004329883562168, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6115915704241144, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5155471776402241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.068849301592419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.988318398536425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.699227237528609, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0665695640814954, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.068849301592419, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9833162248738005, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.325590120558267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8356016778792237, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9088301105743692, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5479827851412136, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5807792800694637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.4164739172035015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4040938228538463, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8492637406714254, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4281713245361394, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.808837804340893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.515678437548185, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8689655865579691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.14313409885348094, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3319907259566576, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.942306441932056, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9109816918380895, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5473413059317975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.988318398536425, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.786059553277119, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7625966185462781, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.810486500525431, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.5659739716845724, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.636747563879748, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7292065037918094, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7135165547648035, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.714070382654935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.596703603142792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6080773774171773, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.222032789181136, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 4.074745038278767, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.05478493542121837, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.824070141258617, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.596703603142792, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4827779504153141, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.809979148347479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4979371813067275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.66225782781228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15741467417822363, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8490499927500332, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.6129201644363063, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6203037788872128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5208767358324459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5113890499072247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.744461463080716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6265078888132924, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.36657923785750857, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.0596088091746867, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7162250344649777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37789756162726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.371161927256846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.02315621670676493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.1235786074959742, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6203037788872128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8532104486427519, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.151537179772627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1831655791418845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3144547879738377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.272238329350783, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.284620507756795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37789756162726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11657466435523234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.744461463080716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2012542302965632, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4428284864652344, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.809979148347479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.36299502041390985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4294148547812278, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3557863794195126, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.5119864737980082, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7162250344649777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8010170023265215, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11657466435523234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6817514687686046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.148478262484821, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3724910273226252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.3235033447799376, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1066500030035178, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.6203037788872128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.23668222589424137, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.15144815378075643, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.151537179772627, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1831655791418845, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3144547879738377, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.0864598849773595, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.272238329350783, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.508698304249667, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.809979148347479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0031429653583812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6817514687686046, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.141071820654422, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3873938614495493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.154530460113928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.809979148347479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.19552560047229528, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7719964515956308, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9082871241003438, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3724910273226252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.272238329350783, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.809979148347479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2950873807308794, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.66225782781228, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5752646422903749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.809979148347479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.362390297964338, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5779803815858784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.148478262484821, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6350691473901282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7658524945778447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.809979148347479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1662733235271172, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4979371813067275, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.028041746721760408, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9226084756309211, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7162250344649777, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.37789756162726, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.11657466435523234, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.259721357259727, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.371161927256846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3724910273226252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.143769106447738, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -2.284620507756795, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4939636009751882, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5155471776402241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.744461463080716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.596220631293313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30824737674704195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3029782971664285, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9609268886746714, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3955645999506674, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8689655865579691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0615592906684161, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.22147695535128, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7017484376625217, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.055289004092679145, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.709081648784095, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.24845710566880141, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.744461463080716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3237677057840584, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.3724910273226252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.7658524945778447, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.809979148347479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9886041652700392, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.676047162244134, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7521142382762473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.371161927256846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.4513617785578152, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 4.135988756811404, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8070949072576303, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.626606390023621, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.809979148347479, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5155471776402241, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.744461463080716, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.9518197975087932, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.603344827596767, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.30824737674704195, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9024966072492059, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.1413282448705473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.9178618101951934, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.484109621525996, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.459167083643476, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.585436443822218, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.0937347954135748, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8454051293524365, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0593957240536835, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9005471856357952, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6131293652083061, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6691286372184277, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.37946204153120483, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9058608447485128, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0900690337542098, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.6628377461547617, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09115086782084858, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7400404797895752, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7931490334107955, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9792776874949428, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.522135428169271, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.8752921194347576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.47158506510299164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.438183658778986, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6844491191783861, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7115695844074759, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12445831023710985, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2634439148872705, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1665371642969187, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.4654962646655045, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08166772420784202, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7180434432038602, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.404577473320722, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.024590733273329723, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.364298176398414, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.5855792003497167, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4900804435846515, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18845312183507884, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.4402205693277677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.45541674697281, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5459540663619806, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7843560882264993, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8004569691613015, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8870167598251406, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6346869761352194, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.8403675027453796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.1057915306204724, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.939015198382053, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.35426584756434154, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.078753718328284, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9876450453074648, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20708013578348683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2800485986850871, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5842278232249836, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.851988076134775, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.7831132061255204, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1665940176793308, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9796295424670012, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.0278337006253038, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.09905696308730075, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7915524221494168, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.328536055508338, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.44490803184489913, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.962756769815205, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.10635453588051258, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.575307183471369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.214256351030121, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2014829320014515, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2982457546639008, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.1946538163737468, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8577736437850059, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -4.290529217386993, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7575676700115808, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5290439533030783, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -4.463986588221901, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6019291810046403, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.801149049880122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.064368632599871, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.149503955616114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.787292066065942, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.8840126671383044, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.373494344715307, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.1799727455439832, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.3104812851046321, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.35239421453953, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.851638434516268, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0640992120252453, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15853420108369237, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.482113760515578, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.2816479656489728, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7718634644823953, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.34717775402815176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.8457097295077904, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09369851718834024, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6619158899793987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.252281966381168, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.537676460155515, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1660953112897088, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4629634081314997, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.263309682968521, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0003031110118092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.6637974705417915, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.8336082894028412, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3946920417580593, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.101313825561941, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.5275593116514754, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5407362786366088, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41199813075049296, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.2124443306962975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0131815244293323, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7481685737292234, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06611106246115644, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2527907937122462, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.846005036863749, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0312753383887174, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -2.4310530963507313, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -5.7332090818562484, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2408270663220737, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.546863152558157, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3682661125852842, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8691130460960375, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.482406979110234, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8855484282272355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.373852965509299, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7825813883984254, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3377815808205598, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.27256880545244, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9509843116884764, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 3.801196142773275, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.4650209947669415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3552917632090566, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4081662581915557, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5420804108746085, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.733250117818026, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0173822653952966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1224759700860896, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.18205567771936507, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.019516847154316, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4945142446658028, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.007184758177329928, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.0057159719677038, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4858809036116233, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2163974098033421, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9629975829317967, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5393606620590553, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9553281138431498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.856902097411289, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3843030979065412, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.581864146454602, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.3677828223449689, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6427539810898343, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8524917524534994, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9556695289849335, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7376714924835923, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7706610309373696, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4442274214911603, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9218559836640572, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4390546632767935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9212005790458353, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5812124835952557, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.408314712558788, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.9508745953530426, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.4604673734853195, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.9644700854703407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6937222361613034, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.9315951548136683, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.08080498057383745, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 3
    created: 0
    members: [9900, 9901, 9902, 9903, 9906, 9907, 9908, 9910, 9911, 9912, 9913, 9914, 9917, 9918, 9919, 9920, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9933, 9934, 9936, 9937, 9938, 9939, 9940, 9941, 9944, 9946, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9966, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9983, 9995]
    representative:
      id: 9892
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.9609268886746714, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8689655865579691, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.21211321959251994, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 19
    best_fitness: 10
    last_improved: 82
    created: 80
    members: [9904, 9909, 9915, 9916, 9921, 9932, 9935, 9942, 9945, 9949, 9996, 9998]
    representative:
      id: 9838
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.2822494200215798, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -2.8085667999236135, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.1642909132342243, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.8799718719558252, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.4855631331673753, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -3.114523852896024, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4943166212492085, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.8198302973501466, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.7219026677537725, enabled: true}
  - id: 27
    best_fitness: 10
    last_improved: 97
    created: 97
    members: [9980, 9985, 9993]
    representative:
      id: 9885
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.9664808759939798, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.572672242236764, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.2632638705396795, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8689655865579691, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3936677945768304, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.35734432624782597, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.5052850444102213, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6824488095723937, enabled: true}
  - id: 28
    best_fitness: 3.8177954098050266
    last_improved: 98
    created: 97
    members: [9905, 9943, 9947, 9948]
    representative:
      id: 9880
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7443137946054892, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -3.5826262216768345, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.7615446414847118, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3313518134000557, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.43769477206662233, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 1.2660333705518994, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.20591718702387407, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -4.67915476548337, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.850857692984877, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.5230107412309453, enabled: true}
  - id: 29
    best_fitness: 3.783371003459179
    last_improved: 98
    created: 98
    members: [9975, 9976, 9977, 9978, 9979, 9981, 9982, 9984, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9994, 9997, 9999]
    representative:
      id: 9823
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7995077167595385, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.08345860263400762, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 3.3162984443511565, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.8293182069387401, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.31522518027677765, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.781213924304659, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2136251288401356, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -6.249228096725172, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2954511195585292, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 2.7388976311886926, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 336
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.2043144443074718, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7041704463238132, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.325379509463586, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.366178526508979, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.6324293501899192, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4341069137393745, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7061007825513218, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.5517229614835326, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9338195931492708, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.05496633450123592, enabled: true}
history:
  - [0, 6.751606492250157, 0.10165681099529195, 0.7067731434969997, 0, 89, 1, 6, 10, 0]
  - [1, 7.982155782135307, 0.3124502121958062, 1.2136564369433425, 0, 133, 1, 6, 10, 0]
  - [2, 9.998735426506189, 0.6231846212034458, 1.7876768941062242, 0, 297, 1, 6, 10, 0]
  - [3, 10, 1.3499708379155444, 2.399010901730126, 0, 336, 1, 6, 10, 0]
  - [4, 10, 2.0624810711091808, 2.7268106541138906, 0, 400, 1, 6, 10, 0]
  - [5, 10, 1.7044840077133854, 2.4792549891760896, 0, 500, 1, 6, 10, 0]
  - [6, 10, 2.0033432052021105, 2.676294794941297, 0, 600, 1, 6, 10, 0]
  - [7, 10, 1.9449545900035217, 2.492225976709753, 0, 700, 1, 6, 10, 0]
  - [8, 10, 2.2387906802632087, 2.4460697004109297, 0, 800, 1, 6, 10, 0]
  - [9, 10, 2.28794575712129, 2.598811055843048, 0, 900, 1, 6, 10.01, 0.01]
  - [10, 10, 2.3402864852263137, 3.0289275180749082, 0, 1000, 1, 6, 9.96, 0.02]
  - [11, 10, 2.2324495736467003, 2.828427217688202, 0, 1100, 1, 6, 9.93, 0]
  - [12, 10, 2.042249616142141, 2.961463817503463, 0, 1200, 1, 6, 9.88, 0]
  - [13, 10, 2.3160266769795763, 3.00266815621245, 0, 1300, 1, 6, 9.8, 0]
  - [14, 10, 2.281946278700376, 2.9415460271412988, 0, 1400, 1, 6, 9.67, 0]
  - [15, 10, 2.233014869400808, 3.0068750887205713, 0, 1500, 1, 6, 9.66, 0]
  - [16, 10, 2.3096876094598517, 3.2041805382861943, 0, 1600, 2, 6, 9.52, 0]
  - [17, 10, 2.8168060863911637, 2.993813806361972, 0, 1700, 1, 6, 9.53, 0]
  - [18, 10, 2.7577847775350564, 3.299900785328917, 0, 1800, 2, 6, 9.39, 0.01]
  - [19, 10, 2.705659478346472, 3.293562600796997, 0, 1900, 1, 6, 9.24, 0]
  - [20, 10, 2.4062328095650845, 3.165428360668122, 0, 2000, 1, 6, 9.26, 0]
  - [21, 10, 1.9893535058867569, 2.686908324273505, 0, 2100, 1, 6, 9.29, 0]
  - [22, 10, 2.158110618168107, 2.8261922968152327, 0, 2200, 2, 6, 9.23, 0]
  - [23, 10, 2.5220175495005708, 3.2968660876132545, 0, 2300, 1, 6, 9.16, 0]
  - [24, 10, 2.088191991526636, 2.7996367334560945, 0, 2400, 1, 6, 9.25, 0]
  - [25, 10, 2.186025671903313, 2.8614230340617284, 0, 2500, 1, 6, 9.27, 0]
  - [26, 10, 2.4097356947961073, 3.0226056117433093, 0, 2600, 1, 6, 9.31, 0]
  - [27, 10, 1.7925969005374158, 2.559346087132238, 0, 2700, 1, 6, 9.3, 0]
  - [28, 10, 2.162314025202873, 2.872936734189754, 0, 2800, 1, 6, 9.34, 0.01]
  - [29, 10, 2.8777781967608007, 3.381323902745469, 0, 2900, 1, 6, 9.42, 0.06]
  - [30, 10, 2.773506357969053, 3.298756389834033, 0, 3000, 1, 6, 9.47, 0.11]
  - [31, 10, 2.6060761167173996, 3.1934738690705577, 0, 3100, 1, 6, 9.35, 0.07]
  - [32, 10, 2.8464320392651516, 3.5145997758447907, 0, 3200, 1, 6, 9.28, 0.02]
  - [33, 10, 2.819904765547818, 3.5007570460176938, 0, 3300, 1, 6, 9.25, 0]
  - [34, 10, 2.3474261304008768, 3.230977234365879, 0, 3400, 2, 6, 9.27, 0]
  - [35, 10, 2.394012398236169, 3.2682560432057715, 0, 3500, 3, 6, 9.36, 0]
  - [36, 10, 2.3919538136556633, 2.754728470668888, 0, 3600, 2, 6, 9.14, 0]
  - [37, 10, 2.7485816550521434, 3.524839765125939, 0, 3700, 3, 6, 9.07, 0]
  - [38, 10, 2.416501781910664, 3.2093543146321286, 0, 3800, 1, 6, 9.24, 0]
  - [39, 10, 1.6326209644762995, 2.617694362489241, 0, 3900, 2, 6, 9.32, 0]
  - [40, 10, 2.2239098911929784, 2.969155521963183, 0, 4000, 2, 6, 9.25, 0]
  - [41, 10, 3.373264753099066, 3.779530905115293, 0, 4100, 1, 6, 9.69, 0]
  - [42, 10, 3.673899656118499, 3.8225444176862315, 0, 4200, 1, 6, 9.85, 0]
  - [43, 10, 3.158103958647902, 3.714338065714271, 0, 4300, 2, 6, 9.63, 0]
  - [44, 10, 2.7471550750441924, 3.656434229039729, 0, 4400, 2, 6, 9.44, 0]
  - [45, 10, 2.414962832608625, 3.304351900118, 0, 4500, 2, 6, 9.52, 0]
  - [46, 10, 2.6024394932088155, 3.461463270133715, 0, 4600, 2, 6, 9.53, 0]
  - [47, 10, 3.243397217451632, 3.650747895294737, 0, 4700, 3, 6, 9.46, 0]
  - [48, 10, 2.8430748408295665, 3.568354005214414, 0, 4800, 2, 6, 9.68, 0]
  - [49, 10, 4.295244663962616, 3.706849359314535, 0, 4900, 2, 6, 9.27, 0]
  - [50, 10, 3.1699759287882965, 3.9278911547370976, 0, 5000, 1, 6, 9.14, 0]
  - [51, 10, 3.0814669483100694, 3.667128824778335, 0, 5100, 1, 6, 9.32, 0]
  - [52, 10, 3.115351993014567, 3.7184542292300913, 0, 5200, 1, 6, 9.33, 0]
  - [53, 10, 3.999788219076527, 4.0338163829961315, 0, 5300, 1, 6, 9.52, 0]
  - [54, 10, 3.667235322184153, 3.845672703676238, 0, 5400, 1, 6, 9.39, 0]
  - [55, 10, 4.317806517338538, 3.9243112805465166, 0, 5500, 1, 6, 9.32, 0]
  - [56, 10, 4.446293399068592, 4.050364433135975, 0, 5600, 1, 6, 9.26, 0.01]
  - [57, 10, 4.358548429751765, 4.240728064752075, 0, 5700, 1, 6, 9.41, 0]
  - [58, 10, 3.766208321551779, 4.159540003208798, 0, 5800, 2, 6, 9.31, 0.01]
  - [59, 10, 4.098663590136324, 3.995518663204845, 0, 5900, 1, 6, 9.18, 0]
  - [60, 10, 3.7045694565195957, 3.8780319928277285, 0, 6000, 1, 6, 9.25, 0]
  - [61, 10, 4.239807851391996, 4.182638282396925, 0, 6100, 1, 6, 9.41, 0.01]
  - [62, 10, 3.49393162241911, 4.084102991291136, 0, 6200, 2, 6, 9.39, 0.04]
  - [63, 10, 3.5617721909984694, 3.8466472682177897, 0, 6300, 2, 6, 9.41, 0]
  - [64, 10, 3.8549679013906903, 3.7119617247101213, 0, 6400, 3, 6, 9.32, 0]
  - [65, 10, 3.5069651388491883, 4.01852514486479, 0, 6500, 2, 6, 9.33, 0]
  - [66, 10, 4.437004526682034, 4.0656139019344595, 0, 6600, 1, 6, 9.65, 0]
  - [67, 10, 2.899538044007662, 3.597328501832102, 0, 6700, 2, 6, 9.64, 0]
  - [68, 10, 3.1238138832411058, 3.7274167092976653, 0, 6800, 2, 6, 9.53, 0]
  - [69, 10, 4.233500834351136, 4.005182424906198, 0, 6900, 1, 6, 9.68, 0]
  - [70, 10, 3.492453001065325, 3.8018739692348857, 0, 7000, 2, 6, 9.8, 0]
  - [71, 10, 3.2300941022885086, 3.343157619439487, 0, 7100, 2, 6, 9.8, 0]
  - [72, 10, 4.944863989016218, 4.173429569538309, 0, 7200, 2, 6, 9.82, 0]
  - [73, 10, 4.566503911118461, 4.032678781007616, 0, 7300, 2, 6, 9.51, 0]
  - [74, 10, 4.757535086427938, 3.986451639937735, 0, 7400, 2, 6, 9.71, 0]
  - [75, 10, 4.96388389577045, 3.973284023725286, 0, 7500, 1, 6, 9.91, 0]
  - [76, 10, 5.324181396657805, 4.104894547591648, 0, 7600, 2, 6, 9.82, 0]
  - [77, 10, 4.903529956749826, 4.3847457608854965, 0, 7700, 2, 6, 9.39, 0]
  - [78, 10, 3.4236107229431343, 3.920075112316203, 0, 7800, 2, 6, 9.29, 0]
  - [79, 10, 3.451138676644698, 3.7353479538959555, 0, 7900, 2, 6, 9.23, 0]
  - [80, 10, 2.891623229458781, 3.5150070518541003, 0, 8000, 2, 6, 9.32, 0]
  - [81, 10, 3.584534449461929, 3.6203330833388834, 0, 8100, 2, 6, 9.31, 0]
  - [82, 10, 2.939717324566057, 3.5113499254377953, 0, 8200, 2, 6, 9.6, 0]
  - [83, 10, 3.2562557633257354, 3.4068134836499766, 0, 8300, 2, 6, 9.6, 0]
  - [84, 10, 3.4271654736439974, 3.868025271195576, 0, 8400, 3, 6, 9.63, 0]
  - [85, 10, 3.3303352154491366, 3.730582054053041, 0, 8500, 2, 6, 9.85, 0]
  - [86, 10, 3.598113215808873, 4.112371065365239, 0, 8600, 3, 6, 9.85, 0]
  - [87, 10, 3.565238576493122, 4.037250113997971, 0, 8700, 2, 6, 9.92, 0]
  - [88, 10, 4.052979170571685, 4.150001691910086, 0, 8800, 3, 6, 10, 0]
  - [89, 10, 3.6281628453704102, 4.088666613762746, 0, 8900, 3, 6, 10, 0]
  - [90, 10, 4.113499829131795, 4.198891225556892, 0, 9000, 3, 6, 10, 0]
  - [91, 10, 3.9708005370236195, 3.9653516082650953, 0, 9100, 3, 6, 10, 0]
  - [92, 10, 3.15532756487732, 3.640159533291102, 0, 9200, 4, 6, 10, 0]
  - [93, 10, 3.092229830462904, 3.832392842426715, 0, 9300, 3, 6, 10, 0]
  - [94, 10, 3.1730933114684494, 3.774708723492119, 0, 9400, 4, 6, 10, 0]
  - [95, 10, 3.8833899652703594, 3.9264474962048506, 0, 9500, 5, 6, 10, 0]
  - [96, 10, 2.6889545296571766, 3.49851094755895, 0, 9600, 4, 6, 10, 0]
  - [97, 10, 1.940259515357057, 2.70176687231326, 0, 9700, 4, 6, 10, 0]
  - [98, 10, 3.6307908312608412, 3.894636321732474, 0, 9800, 6, 6, 10, 0]
# checksum fnv1a64 0384c1d47d3f648f
