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

rng: 4522625556555496711 1345926332862551805 17938711919969210301 12628418160110949278 5931224772218288388 11540777406228298607 10021935769088410855 9424362304362327831 4033237303084109599 11745220851505151080 9339365880957790310 12268810902014314347 15851509461859372862 18189124493979320583 5406312030284496482 195895761741368103 6460421758202397453 13098607788284307920 15809360934488911728 4502442789078429090 9301893816297905061 14322551752165869428 5384982929193658411 9035284470063692404 17391701467863282274 12387215201670622320 7020661532748652832 16947229539978894902 17924268161915368708 12389260721557998097 2076042096129257008 3157052638040013884 16119251682710261875 9558047794231683356 18063545607700525812 13714482684044509193 14495143407312480846 2886888924285774803 2731363914085325253 13636047487420305082 16161210193344256528 16993040108837925883 13440852580754779902 6931868715053589344 14496183924017556838 10356954013604844820 497549940517622704 8494168651430408216 6323650044058241281 5702007301309080536 11558767405961332620 14382697435016158560 2017212923803860580 3777355232056172497 299891732426205131 11834335676623313511 8928524034936119043 955661413217856736 10236586981809630001 6383802997644366788 17992749853384855706 994518841940218068 3660923426329857191 2540193209403871311 5063118097360949728 6211203062529028737 15024777261569722935 8739200426780930907 11466519643574504919 432292626051799241 14730956269656408304 119293662573671549 181383978734715901 8561143215127206753 14636852675190541182 3733536734659431613 4174678666966543767 9749841788173525312 11635619893099158820 309285429591204672 11704834115402530518 2895182638489022004 2302018819234398292 791106398158755488 14560697910443178936 5944136853897085259 3070673126046586520 510232816571797691 17218793965859530289 2646236789288586444 7642673640813542715 5912318858854889638 6919350760897215556 2739265723678705488 1859906331013310016 8048695902272077210 5524208702378834401 15974129238600318984 15636762391728113549 7223447656012804244 3144114135435659646 1255716814545609735 17662285481582212238 683379610482461885 1719360669745048023 17493508223590698726 2093121379852443094 576229220634356941 2778256141610727991 14572293937410171244 8232444622590651911 15490334805275511747 2674409371413714255 496451291429955236 7716904002303238193 4055422550182705013 1261559494015948354 4298545705663213180 16622560391172961427 12685117410853006506 9454085437838631004 15516497460574165538 17748569533883648111 6008762787061195874 18315734721246337255 15031093780138661675 3706955499794752165 17349104426240987684 6293795575929279891 13896493932973819849 2302326246908550591 14994832462556212871 1935119766937749971 4288055561879944346 862731388716438525 13719999586098005709 4433829757374342547 4490307367514372247 5164028063045119482 17766993127874629341 9201896202934035810 14146077390044491889 10881297409254853746 14231314062647888303 14032291017353329781 13925323694887665687 11889547374962574881 7405886323415302084 14835029064796914377 9267930630333566372 16237620371804970049 11351162344259520195 11226789964672473427 9486951802663324936 4878205808157106723 14819612549621263621 819976462100868659 12801467992497878035 4155225375981086946 3242568301864045400 11981904029823826230 14068526673790665282 16474319233180945993 15041843686825420413 14641233951132280106 11679773408962710029 8890556032650644166 6378277742206573065 6197587372701426848 7859766910562733215 17105321505711701715 5343662435286897011 295563709795492969 15774894036283441368 12583362645800516117 5652291227704368676 15912996243084691542 5662903266233304207 12231829079472905570 7549741997556010059 13844893018548509642 3138502078380778896 4603446141547217674 13632338129404755929 5975552090053615185 5356079049409655627 13344455296764697271 13287389736960942951 5911785080993011999 5794718870300172189 13958628268727678426 12468519085968951023 4960900394089400778 13181393673215559495 14699664014221070739 1740531688644382937 13910047763821717141 8717031193760872157 10638541336659508279 8923308194333949882 8254755773818645507 3853927587723392819 18085628285741756833 11234894274540150794 14935612247547680746 10948266086932224314 16915339257542971911 5834906165841447634 1978620057795120299 15659151744511792696 3524727068390767369 6516718120143764584 4541671232367754237 17093055074228068691 15154779202161588910 2243012746623009466 13270713168135875881 11860643156182321614 9595053969961780178 385084671017916149 2028550935035683980 16057283576324020578 13659912748133994356 1869679501217648859 7046833587557766358 14571904661731215336 760753248388451353 654250241963331323 4387325407253995934 7533504139821984396 12273871358274033532 15626189002327273959 5627670319489882614 8679095472032567375 8354534918374772111 2829169087875237876 4181153292509821830 13811049752925678713 440289470949745506 16807296416057067149 768066931589852254 10818793007680357269 7364289917235918507 9887088943937215948 18256341990259252126 13442689119393287395 15514061645640839963 3575528110624058946 12265515492204877431 16865763870139847372 3841504488733287551 16474958713678976692 12768884483655649344 18404272851874752724 14770090380435348623 6719943846598854995 12027531697262014667 18399772332575609268 14982105810958051257 1818362475985729749 1739828105602994903 10226622896343400917 16372666108170180956 5019682755504658328 7146151916452210061 5137692670602913211 14541246320280529218 9398349419664783012 5703477274352970081 10672433296327746141 17304152050259347370 15848203436704513683 4022263477857001264 13714632758824399964 10125795198122518162 386092777247368177 10146133670421284803 12054968793181126695 16722128173773432893 14391209918984797478 3841024130904269907 16692352340591203644 13334514567981301519 3825893936020059363 16403993781590167725 10652235906240135705 8957076200006035519 13057591353014406186 3924140033625670847 14798121572938982078 1564984357705447094 4181109101271164438 1530677068509327864 5176863617984684387 6392130663199148430 13313261014197061450 277885349769665778 15855031549557778491 2223703704988945367 2057085983300910743 14422016691420789471 6627943950367633889 17051193734746507546 6631177927842009140 1656195098579052202 18120776730548445510 748202756364894679 4917263592430977004 9581606173826977106 5820682957576051082 11407504658654876596 5431134700711529071 223
next_genome_id: 10000
next_species_id: 28
threshold: 6
innovations:
  next_node: 13
  next_innovation: 23
  connections: [[0, 5, 0], [0, 6, 5], [0, 8, 12], [1, 5, 1], [1, 6, 6], [1, 10, 16], [2, 5, 2], [2, 6, 7], [2, 7, 10], [2, 12, 22], [3, 5, 3], [3, 6, 8], [3, 11, 18], [3, 12, 20], [4, 5, 4], [4, 6, 9], [4, 9, 14], [7, 6, 11], [8, 5, 13], [9, 6, 15], [10, 6, 17], [11, 6, 19], [12, 5, 21]]
  splits: [[0, 5, 8], [1, 6, 10], [2, 6, 7], [3, 5, 12], [3, 6, 11], [4, 6, 9]]
genomes:
  - id: 9900
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4784125905529989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 9901
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27339436400939876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.733543112397825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6828439350211486, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7470637092257539, enabled: true}
  - id: 9902
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0259936198218231, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.7685054925021644, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5628426931171358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6775488989881797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.978391228196847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 9903
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4571996526680448, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.274208560158975, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6013295709092337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.16556447345781988, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7767462705555234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6546031151834587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 9904
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.16195563828045073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.2822228754145185, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8013894825408074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9426466557601048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13148105302835833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9905
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.21512439008675788, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.311746509201184, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.397374172652792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49479377362814214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9906
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6946431158970355, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5240961665320882, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2565162930665232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.13207416375818304, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9023988741050812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3725071245924965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4918865726542093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6180940377174751, enabled: true}
  - id: 9907
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8607366782048059, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5869620485189311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8491412622595134, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9593290918855801, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7331634170387458, enabled: true}
  - id: 9908
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.07293273794499333, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.0670853312361358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.2925414133648243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.0929500942601065, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 9909
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3531343793801631, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7002315395470632, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5855492671947828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6694960802338299, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026409026880250153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 9910
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8678205897208158, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5112164949627659, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9057017059932431, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.258312596498461, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1928428153053483, enabled: true}
  - id: 9911
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9776491958879698, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.17304726460962028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3408038942030824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.397374172652792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1460180036095335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1531964951993885, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7274243156491911, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9912
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5682840255718837, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9805786042770763, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41175410690465586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3451143131865806, enabled: true}
  - id: 9913
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.5332256788047908, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911593986822665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6346143711741292, enabled: true}
  - id: 9914
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7643204948193487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.12443895546087536, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37389884634003445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9633916462474684, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6899052274522518, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7647090627238103, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5982954734080739, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0141279977628561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6274587385354505, enabled: true}
  - id: 9915
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15306332987966498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.41985845748017936, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5748882026481081, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.24750407687368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1441639617664436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1850511301926496, enabled: true}
  - id: 9916
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.6324672972500904, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2644713470195257, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3908261106424655, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717844558954455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3931431215155252, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.117713196110194, enabled: true}
  - id: 9917
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972661324743443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3254422950689169, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6197674135252536, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3460541773662396, enabled: true}
  - id: 9918
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4016912021410515, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8268094313319532, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.1300737081041574, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9590424538800696, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 9919
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9776491958879698, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.06512994134502678, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.7430031441444822, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1898833160273774, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5980494504796473, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7304597907423325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8167888718495309, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3993945485294135, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.154332878572077, enabled: true}
  - id: 9920
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7788846729981019, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21471656758471275, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3343703772163225, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5855492671947828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.6180333503718431, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2886078153733243, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026409026880250153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4224455178595792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.5447942376621937, enabled: true}
  - id: 9921
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8626929300990206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41175410690465586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6306475196108793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1911137302653003, enabled: true}
  - id: 9922
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02109546138487972, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.7147327563238315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5092757277459723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6166661612527358, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.574741458611447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6756277116631036, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5716906948669032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1943124424561184, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3857304956267882, enabled: true}
  - id: 9923
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -1.3096379446675712, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.259049490888353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3311749433251343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41175410690465586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8647285011599706, enabled: true}
  - id: 9924
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.0871652234312914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.59821837497109, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7315403133613191, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.4979577553218476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27339436400939876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8038111563457988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4857521122922288, enabled: true}
  - id: 9925
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0259936198218231, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.8305250962117054, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9334302794954605, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.9219214915405654, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1850482006170756, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9926
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02109546138487972, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.3672368965746966, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6850557560896399, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7509245082261005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 9927
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.4640902080458893, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1441639617664436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1196248210893645, enabled: true}
  - id: 9928
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02109546138487972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.188313664368423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37389884634003445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4215514279101162, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6286767236660749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8626929300990206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2851290563291098, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3617404121472871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1196248210893645, enabled: true}
  - id: 9929
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04615164567593216, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.381240698887157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9023988741050812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.336194390135623, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9190785939843846, enabled: true}
  - id: 9930
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.07313183667289125, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.15527131875685118, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.518115527407489, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.17038522363287578, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9219380762202317, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.312308773201785, enabled: true}
  - id: 9931
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11327022257723107, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.4475924037059005, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.10340341448976309, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5855492671947828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911593986822665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4224455178595792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8847220148512704, enabled: true}
  - id: 9932
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.31384633337483403, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911593986822665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9835301525856465, enabled: true}
  - id: 9933
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.5972661324743443, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.03302008217102413, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05155660501307496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.7723030410539183, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5134506045296177, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1911137302653003, enabled: true}
  - id: 9934
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7538347778281562, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4502348454881768, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37389884634003445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -2.002709712999523, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6286767236660749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5913066735055855, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8298736907792021, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0141279977628561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6274587385354505, enabled: true}
  - id: 9935
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.6172171220332456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2801135977947618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3330288622389137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3796258836650425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8909188289264552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717844558954455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.719667098401418, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.4286142341010275, enabled: true}
  - id: 9936
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9776491958879698, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.3434397202224164, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9873512567178748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3408038942030824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1460180036095335, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6230678909326656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.226383518512507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9549229174406344, enabled: true}
  - id: 9937
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.7147327563238315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.574741458611447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41175410690465586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.829503411061245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9670293250521449, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1911137302653003, enabled: true}
  - id: 9938
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2796834813008432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9864992533638968, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1027112917989876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911593986822665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9940817413302916, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 9939
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.424665689445116, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05155660501307496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41175410690465586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0905139185652304, enabled: true}
  - id: 9940
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4180710266856702, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.4643787168286757, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.5436284008280602, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.26287973972255685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5855492671947828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9025837634319804, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7269636308091234, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4224455178595792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9941
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.733543112397825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0074839438152665, enabled: true}
  - id: 9942
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2796834813008432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.733543112397825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6546031151834587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.967958439020649, enabled: true}
  - id: 9943
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02109546138487972, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5513302266968367, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3157726662363533, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.9099801647086094, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3796258836650425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4745496879142021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.07507195721786608, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7945524183253097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0156104791511433, enabled: true}
  - id: 9944
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9070968162257441, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7509245082261005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0952954740271474, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4745496879142021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5716906948669032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3617404121472871, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1196248210893645, enabled: true}
  - id: 9945
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16195563828045073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9979566384161923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3147962599707244, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9426466557601048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13148105302835833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9058819800076834, enabled: true}
  - id: 9946
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7098449747158566, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11183869033085381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.381240698887157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5636255697144477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1516861365196043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1441639617664436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1196248210893645, enabled: true}
  - id: 9947
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.963653835149392, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4481700662828376, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32082428631211046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7298329830423812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5308468573175391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6274587385354505, enabled: true}
  - id: 9948
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8441446775667584, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7509245082261005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8013894825408074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5716906948669032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 3.099163578295512, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13148105302835833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1196248210893645, enabled: true}
  - id: 9949
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.3969733337952128, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3190851537338518, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.21455935775836382, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.574741458611447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717844558954455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1796534699261212, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6371255843267587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1911137302653003, enabled: true}
  - id: 9950
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05155660501307496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4168828380129652, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2814255796060687, enabled: true}
  - id: 9951
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4588982624276453, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2801135977947618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11183869033085381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.381240698887157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5716906948669032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1441639617664436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4965974937949544, enabled: true}
  - id: 9952
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02109546138487972, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6849396574374327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.068015822138792, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4745496879142021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9307608122362965, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04426874128264835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9461081321643137, enabled: true}
  - id: 9953
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4180710266856702, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5855492671947828, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026409026880250153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.4224455178595792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.19001711677785027, enabled: true}
  - id: 9954
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5101592149175458, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2846042533548632, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.024276270286026413, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27339436400939876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.733543112397825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7470637092257539, enabled: true}
  - id: 9955
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.253659871352548, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6806499055379565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7509245082261005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.485111503834844, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.397374172652792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4355360854203667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7873873731109754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.330899348348936, enabled: true}
  - id: 9956
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0259936198218231, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5628426931171358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.6775488989881797, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.14648055932534487, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.0787734148303374, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 9957
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7643204948193487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.6081250834162861, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49479377362814214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6274587385354505, enabled: true}
  - id: 9958
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.181094539431654, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16195563828045073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15306332987966498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9979566384161923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.381240698887157, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.24750407687368, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13148105302835833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9550577723519191, enabled: true}
  - id: 9959
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6969081198020943, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.16195563828045073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4315838476015097, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9979566384161923, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20168487530113444, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3428315320078504, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5016116456391436, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7945524183253097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9550577723519191, enabled: true}
  - id: 9960
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16195563828045073, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5886655725215449, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3848396857457415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8013894825408074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.733543112397825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9426466557601048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13148105302835833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.9645654077023689, enabled: true}
  - id: 9961
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.7147327563238315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2796834813008432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.412984527277932, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.756927444832283, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717844558954455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5905776485225667, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4147295995798489, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.967958439020649, enabled: true}
  - id: 9962
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0259936198218231, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.9749917954931917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5384739814025066, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0141279977628561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 9963
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5092757277459723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05155660501307496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7124759253041385, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 9964
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2925576370150633, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6590543665633953, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1516861365196043, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911593986822665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7389583710921807, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.967958439020649, enabled: true}
  - id: 9965
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2860952024275347, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.7147327563238315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9952777653118935, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3330288622389137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.574741458611447, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717844558954455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.829503411061245, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7264531496465545, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9966
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.36663226004292127, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.8069351496145911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7771499834336681, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7509245082261005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6286767236660749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4745496879142021, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5716906948669032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.5254654078670762, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8186580776600411, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.0673751281728423, enabled: true}
  - id: 9967
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.08380119608441117, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.17304726460962028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.24628081009810587, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6849396574374327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3311749433251343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.587298429422391, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04426874128264835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9968
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4419169146656157, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.199369797855605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.397374172652792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49479377362814214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7873873731109754, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7875043290141602, enabled: true}
  - id: 9969
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3434604796656576, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9848551638195191, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.207464784098759, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 9970
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4784125905529989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8089654106160308, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.8892204673478479, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 9971
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02109546138487972, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5628426931171358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.130231792955866, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5716906948669032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1957591779856303, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02030815348918058, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1427299342029476, enabled: true}
  - id: 9972
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.8069351496145911, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.37389884634003445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4560065818691514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8626929300990206, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8776167060183404, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6855778853843613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.600099056565435, enabled: true}
  - id: 9973
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.3772415507839283, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1560951137964617, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.27339436400939876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.733543112397825, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9157716218179487, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9974
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8023520535106083, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.5247051870492, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.40075782933513976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.430656455531511, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2678187110932494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9975
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0998891602626593, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.17304726460962028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20840668879064983, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.007313184957114513, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6167972089671988, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -2.226383518512507, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.9549229174406344, enabled: true}
  - id: 9976
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.26291776017824453, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.06475958365679733, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.9703519484865475, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9288878402906178, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.026409026880250153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9977
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.0845277457321023, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5092757277459723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.1358752520895953, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.9632445117889992, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 9978
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02109546138487972, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.7509245082261005, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6651030405976206, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.613396952071524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7418020699083931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6484171306769153, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6919621501473951, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 9979
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.7677974176494295, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.02215118202596785, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7778128194704379, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2560148013078187, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.27952247679169995, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3460541773662396, enabled: true}
  - id: 9980
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.2635519390263648, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.17304726460962028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.0541546704143507, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8784523575841371, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3311749433251343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1274533906530848, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.6195734948782747, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4918865726542093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.2615090110651734, enabled: true}
  - id: 9981
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.8067229378695973, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.7147327563238315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5092757277459723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3330288622389137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7298329830423812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.717844558954455, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.133020957484357, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9497364325728277, enabled: true}
  - id: 9982
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02109546138487972, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.2082384852093332, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2801135977947618, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4508328378891386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3796258836650425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8909188289264552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5716906948669032, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7553239345091254, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7945524183253097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4965974937949544, enabled: true}
  - id: 9983
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3699230169470336, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5092757277459723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.608562178347669, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9522749741202028, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.5701767665332826, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7418020699083931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.6078239753620678, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 9984
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0588641088647786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.45592426925003326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.6956345835988459, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.019209142277152785, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5181512778988457, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4198475227516623, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.3460541773662396, enabled: true}
  - id: 9985
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7643204948193487, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9749917954931917, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.0258128637184096, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.32082428631211046, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7298329830423812, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5182446112115278, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0141279977628561, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6274587385354505, enabled: true}
  - id: 9986
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 2.018009704493944, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.7638197179146, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.0649079839724345, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7357149384707873, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.1795719556841573, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6546031151834587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.967958439020649, enabled: true}
  - id: 9987
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 0.264199869765677, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.9873512567178748, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8698628731828216, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3408038942030824, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
  - id: 9988
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9189523779748563, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2796834813008432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.3036974126215215, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911593986822665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6546031151834587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1693885284873349, enabled: true}
  - id: 9989
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15306332987966498, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.11183869033085381, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.82133200541884, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.571988526219165, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3975928698951763, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3235045233596163, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.1441639617664436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.1196248210893645, enabled: true}
  - id: 9990
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02109546138487972, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.6172171220332456, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.2796834813008432, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.28183124647195057, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.3796258836650425, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7945524183253097, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.4965974937949544, enabled: true}
  - id: 9991
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7356793350891311, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.199369797855605, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.0012838422086458579, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.45815023499590213, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.9424226664473918, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.397374172652792, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8422455480505056, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49479377362814214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.10715905509030355, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9848274589165305, enabled: true}
  - id: 9992
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.02109546138487972, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.8465364012600383, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.4508328378891386, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6286767236660749, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8909188289264552, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4032151299964344, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.881255873488867, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.3305385206877998, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.9982781510580074, enabled: true}
  - id: 9993
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.664379988848737, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.16536786407256956, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.9964956932857271, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8013894825408074, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.6654966871334307, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.9426466557601048, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.13148105302835833, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.9550577723519191, enabled: true}
  - id: 9994
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0259936198218231, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.9109459067075978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.259049490888353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.4560065818691514, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3311749433251343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7418020699083931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6855778853843613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8752415332817415, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 9995
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0259936198218231, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.5504142037257134, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8097722938122001, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0911593986822665, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6546031151834587, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.967958439020649, enabled: true}
  - id: 9996
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.2640912448966166, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.3330288622389137, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5628426931171358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8512293461117093, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.8504090212230735, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7403004440931742, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.230362125519494, enabled: true}
  - id: 9997
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: 1.747697511408942, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8059433521731976, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5628426931171358, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.05155660501307496, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41175410690465586, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1911137302653003, enabled: true}
  - id: 9998
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0259936198218231, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.9109459067075978, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -2.259049490888353, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.07002632175863, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.3311749433251343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7418020699083931, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6855778853843613, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.547265648907054, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3728120586533128, enabled: true}
  - id: 9999
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6620245844264205, enabled: false}
      - {innovation: 1, source: 1, target: 5, weight: -0.17304726460962028, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.2846126972234899, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.087092779712245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.38589540072068484, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.49479377362814214, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.04426874128264835, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7844935382215108, enabled: true}
species:
  - id: 0
    best_fitness: 0.01122446166626749
    last_improved: 23
    created: 0
    members: [9900, 9901, 9902, 9903, 9904, 9905, 9906, 9907, 9908, 9909, 9910, 9911, 9912, 9913, 9914, 9915, 9916, 9917, 9918, 9919, 9920, 9921, 9922, 9923, 9924, 9925, 9926, 9927, 9928, 9929, 9930, 9931, 9932, 9933, 9934, 9935, 9936, 9937, 9938, 9939, 9940, 9941, 9942, 9943, 9944, 9945, 9946, 9947, 9948, 9949, 9950, 9951, 9952, 9953, 9954, 9955, 9956, 9957, 9958, 9959, 9960, 9961, 9962, 9963, 9964, 9965, 9967, 9968, 9969, 9970, 9971, 9972, 9973, 9974, 9975, 9976, 9977, 9978, 9979, 9980, 9981, 9982, 9983, 9984, 9985, 9986, 9987, 9988, 9989, 9990, 9991, 9992, 9993, 9994, 9995, 9996, 9997, 9998, 9999]
    representative:
      id: 9804
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.3705696688245588, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.2234572537438329, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5092757277459723, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.600648749962693, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7352897961609164, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.3605681140854524, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.0958401767878219, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.2631725681404478, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.542963753869733, enabled: true}
  - id: 27
    best_fitness: 0
    last_improved: 98
    created: 98
    members: [9966]
    representative:
      id: 9809
      inputs: 5
      outputs: 2
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: identity}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1955521338638333, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.4654405678278517, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5921762936771022, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.7509245082261005, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.731728106909686, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.3459252486667381, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6558062871590966, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.14146089954380875, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.1441639617664436, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.1196248210893645, enabled: true}
champion:
  fitness: 0.01122446166626749
  generation: 23
  genome:
    id: 2385
    inputs: 5
    outputs: 2
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0350664336050914, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4784125905529989, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.07647838637538468, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7029562832766314, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3259118521337947, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.13891730465819072, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7643173722395447, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4496143798818075, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5887230110253368, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.6082152785444679, enabled: true}
history:
  - [0, 1.0536635950749549e-132, 1.0536635950749549e-134, 1.0483820400361766e-133, 0, 86, 1, 6, 10, 0]
  - [1, 1.0536635950749549e-132, 1.0536635950749549e-134, 1.0483820400361757e-133, 0, 100, 1, 6, 10, 0]
  - [2, 5.461089904921308e-23, 5.461089904921308e-25, 5.433715848306484e-24, 0, 282, 1, 6, 10, 0]
  - [3, 5.461089904921308e-23, 5.461089904921308e-25, 5.433715848306467e-24, 0, 300, 1, 6, 10, 0]
  - [4, 5.461089904921308e-23, 5.461468205855052e-25, 5.4337120592748775e-24, 0, 400, 1, 6, 10, 0]
  - [5, 2.8663164913812944e-22, 3.412425481873425e-24, 2.897854168443837e-23, 0, 565, 1, 6, 10, 0]
  - [6, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 600, 1, 6, 10, 0]
  - [7, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 700, 1, 6, 10, 0]
  - [8, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 800, 1, 6, 10, 0]
  - [9, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 900, 1, 6, 10, 0]
  - [10, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1000, 1, 6, 10.01, 0.01]
  - [11, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1100, 1, 6, 10, 0]
  - [12, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1200, 1, 6, 10, 0]
  - [13, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1300, 2, 6, 10, 0]
  - [14, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1400, 2, 6, 10, 0]
  - [15, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1500, 1, 6, 10, 0]
  - [16, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1600, 2, 6, 10, 0]
  - [17, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1700, 2, 6, 10.01, 0.01]
  - [18, 2.8663164913812944e-22, 2.8663164913812942e-24, 2.8519488996959095e-23, 0, 1800, 1, 6, 10.02, 0.02]
  - [19, 6.110871412763339e-22, 8.977187926077474e-24, 6.689739951708993e-23, 0, 1999, 2, 6, 10.01, 0.05]
  - [20, 6.110871412763339e-22, 6.110871412763339e-24, 6.080240285473532e-23, 0, 2000, 3, 6, 9.93, 0.01]
  - [21, 6.110871412763339e-22, 6.110871412763339e-24, 6.080240285473532e-23, 0, 2100, 1, 6, 9.94, 0]
  - [22, 3.6618185347640616e-11, 3.6618185348251703e-13, 3.643463439053795e-12, 0, 2278, 2, 6, 9.69, 0]
  - [23, 0.01122446166626749, 0.00011224461702885677, 0.001116819834585297, 0, 2385, 1, 6, 9.54, 0]
  - [24, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2400, 2, 6, 9.88, 0]
  - [25, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2500, 2, 6, 9.77, 0]
  - [26, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2600, 3, 6, 9.72, 0]
  - [27, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2700, 2, 6, 9.39, 0]
  - [28, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2800, 3, 6, 9.38, 0]
  - [29, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 2900, 1, 6, 9.45, 0.01]
  - [30, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3000, 2, 6, 9.45, 0.05]
  - [31, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3100, 3, 6, 9.46, 0.08]
  - [32, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3200, 2, 6, 9.32, 0.03]
  - [33, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3300, 3, 6, 9.37, 0]
  - [34, 0.01122446166626749, 0.00011224461666267494, 0.0011168198346220984, 0, 3400, 1, 6, 9.24, 0]
  - [35, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3500, 2, 6, 9.47, 0]
  - [36, 0.01122446166626749, 0.00013334417261995628, 0.001134294430367548, 0, 3600, 1, 6, 9.58, 0]
  - [37, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3700, 1, 6, 9.73, 0]
  - [38, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3800, 2, 6, 9.6, 0]
  - [39, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 3900, 1, 6, 9.63, 0]
  - [40, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4000, 2, 6, 9.59, 0]
  - [41, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4100, 1, 6, 9.62, 0.01]
  - [42, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4200, 2, 6, 9.6, 0.02]
  - [43, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4300, 2, 6, 9.51, 0]
  - [44, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4400, 1, 6, 9.48, 0]
  - [45, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4500, 1, 6, 9.46, 0]
  - [46, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4600, 2, 6, 9.33, 0]
  - [47, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4700, 1, 6, 9.43, 0]
  - [48, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4800, 3, 6, 9.35, 0]
  - [49, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 4900, 3, 6, 9.45, 0]
  - [50, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5000, 1, 6, 9.44, 0]
  - [51, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5100, 1, 6, 9.47, 0]
  - [52, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5200, 1, 6, 9.33, 0]
  - [53, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5300, 1, 6, 9.3, 0]
  - [54, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5400, 1, 6, 9.34, 0]
  - [55, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5500, 1, 6, 9.47, 0.01]
  - [56, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5600, 1, 6, 9.44, 0]
  - [57, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5700, 1, 6, 9.53, 0]
  - [58, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5800, 1, 6, 9.39, 0]
  - [59, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 5900, 1, 6, 9.25, 0]
  - [60, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6000, 2, 6, 9.33, 0]
  - [61, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6100, 3, 6, 9.35, 0]
  - [62, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6200, 3, 6, 9.32, 0]
  - [63, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6300, 1, 6, 9.4, 0]
  - [64, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6400, 2, 6, 9.46, 0]
  - [65, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6500, 3, 6, 9.44, 0]
  - [66, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6600, 1, 6, 9.39, 0]
  - [67, 0.01122446166626749, 0.00011224461666268978, 0.0011168198346220954, 0, 6700, 3, 6, 9.39, 0]
  - [68, 0.01122446166626749, 0.00022448923332534982, 0.0015714246332774475, 0, 6800, 4, 6, 9.52, 0.01]
  - [69, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 6900, 2, 6, 9.47, 0]
  - [70, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7000, 1, 6, 9.45, 0]
  - [71, 0.01122446166626749, 0.00022448923332534982, 0.0015714246332774475, 0, 7100, 1, 6, 9.41, 0]
  - [72, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7200, 1, 6, 9.5, 0]
  - [73, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7300, 1, 6, 9.55, 0]
  - [74, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7400, 2, 6, 9.53, 0]
  - [75, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7500, 1, 6, 9.56, 0]
  - [76, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7600, 1, 6, 9.51, 0]
  - [77, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7700, 1, 6, 9.59, 0]
  - [78, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7800, 1, 6, 9.6, 0]
  - [79, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 7900, 1, 6, 9.42, 0]
  - [80, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8000, 1, 6, 9.61, 0.01]
  - [81, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8100, 1, 6, 9.38, 0]
  - [82, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8200, 1, 6, 9.45, 0]
  - [83, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8300, 1, 6, 9.52, 0]
  - [84, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8400, 1, 6, 9.64, 0.01]
  - [85, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8500, 1, 6, 9.91, 0.04]
  - [86, 0.01122446166626749, 0.00011224463633176294, 0.0011168198326452958, 0, 8600, 1, 6, 9.86, 0.04]
  - [87, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8700, 1, 6, 9.91, 0]
  - [88, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8800, 1, 6, 9.89, 0]
  - [89, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 8900, 1, 6, 9.83, 0]
  - [90, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9000, 1, 6, 9.73, 0]
  - [91, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9100, 1, 6, 9.73, 0]
  - [92, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9200, 1, 6, 9.71, 0]
  - [93, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9300, 1, 6, 9.69, 0]
  - [94, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9400, 1, 6, 9.64, 0]
  - [95, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9500, 1, 6, 9.66, 0]
  - [96, 0.01122446166626749, 0.00011224461666759335, 0.0011168198346216073, 0, 9600, 1, 6, 9.6, 0]
  - [97, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9700, 1, 6, 9.66, 0]
  - [98, 0.01122446166626749, 0.00011224461666267491, 0.0011168198346220984, 0, 9800, 2, 6, 9.62, 0]
# checksum fnv1a64 52cd56ec52c1b7fe
