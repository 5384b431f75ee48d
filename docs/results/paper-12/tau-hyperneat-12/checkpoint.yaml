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

rng: 9581804913856653317 5437548131241090777 2993229779383613992 12438927106983153647 4376990135458917270 11639555088134430810 10463282088948096052 13825997993449087850 2179621022290318629 1396571739882008790 12225371008571233783 10426898738851500103 2997867381936271614 12297095011182148574 11858662419346512134 6778228003704000879 7618663707291584228 7597498123865105745 6415986932987637673 933379454670853881 17214032225653903096 11709110535264398884 11714132082778082972 12954766891096490932 13821084613183995918 3532539179401015099 4983197095020468492 14667921163578926015 8114069898793743208 5800880600429157882 4635842151660899293 956191070230808158 11069090096337893912 13686806540360230209 5779677586160067007 512634197957128611 11322457854501750058 7265367099720927080 15096126195656295949 13206313060144803228 17629355782918779950 15087688931941330672 7056043723566769935 9843342767070444314 5047815290000193149 17331224978146514125 13236227732784963899 10171160680136429974 9247066014999635720 451486797076563641 8324457362237146845 7451138566874030373 3932444490604692231 11349403896843239698 10267778732018187101 11314719087287801846 7182528783994519068 16985070764243988313 12193581288619583993 3908300643339763288 2530026127689544384 17700372262972130168 2418627435317395964 4188437419021743055 13080388562461229865 2233126800694841718 14373070181347618594 18427045388339040561 2365192097710076838 4200228335099735811 11438860005329269153 15535811397592353447 3690575247569397585 14155909916569161494 18263494415379026094 4158943174951760978 4572039079879920303 4676553963017964418 5777431045437624080 16925442554740069894 2597815064348383810 9241824794735579224 7135565161817639121 12250700217514296196 12466631231783257268 16163068915563704212 16511051458576103444 14059629878119052349 10457430606567106790 8945769006419423511 17756387365863947759 15803689310987025673 17314469560854528347 11790282920188462666 14144895459072924604 116455064043611067 12525332569962975207 6691478003605890775 3059930736082372407 2836931940529312020 12939099161306556160 2229976795250245506 706440949664460331 2876556850479635617 7910995757834671194 15559459111732761730 4113317995040334396 7984612910874669636 11502525876893600097 10078759421770801898 14095767822476839874 15955181518311993403 10115126483869643982 7949077154585888600 12763757879615822721 12230897814405690531 2569890749780697182 15329207339232418201 12691169415998904780 17709011452829097397 12577285276508456309 17804928346129622588 14192320226531004186 4162857803053721877 15499348233386023637 10308084489453106361 13213113684468587620 8962734994673303228 6575642022169767101 18239906141023266698 9239477929779554284 16150189657997986063 4567950417975873778 1871551251267009480 16693350763655225976 4109190811823165831 16152703451872805541 8856072579028668167 9510197849936922391 16613978471829178444 9630255473950551579 16600736427416680468 14057829080494831686 16956535288906787213 18064694239877310869 1038799774861647363 3872576123985054825 5564552981739792992 4590981971701398694 8466522742973144069 11826538674388584147 12070434633096620107 6357498641888030383 8080222361482959777 17951277949998076861 16079969260780356852 14635350685890351495 16445234209455548530 14405003953445141520 15380286247093778982 14162441270600048036 12720696767336334836 18307732235539935304 4870773370067633787 15746450295615580169 17677305797334429531 16979503510389326236 9769410987313918756 5109261006513568380 10575319743242540201 14988252207752352343 12343569211740005351 7575189151120379271 6135886904156771192 1902854678946138811 7974142261215032112 9397862606970912187 4257269005783148542 11821509167856587130 206003238094764236 12230233124278288632 12339246949036111013 13495755065045913291 14764431757832550667 6566268303423877096 11146016552064421358 14581293397834272329 10577183124775204973 15854986727840167831 11865571319297380526 5564178013083421459 6808757389060867362 184205917846228803 7338770040834737897 10788725058674724846 14738863672568872472 16312248847057196242 16557770012735518136 707404402982259278 17897856582692168759 12574491873147519671 2084767303701931201 3218995022650858804 7542887897309273726 4438031290667806410 6004233515028418017 10885711294775290234 17727856266647454389 11838704560675297982 7981333310790368662 10896375605534262713 8630863654503680057 8209074214177472033 9827009933290759066 8785471365403276388 12717668839436553474 5178600665444035894 13459962794834892846 11674640125810375678 10885720682183580799 4390648478686254182 3445039194194627445 10430973183390407533 4187013742754599807 15824420250650731004 14135611899611816744 11889992329422140849 7012835562176219554 2687713297066363485 10640520692612283231 11900550091308875443 14163215836684917945 1146482081664154295 3419412347351027624 3513765014103571081 15408746104700960992 16092585207106515764 881403315980669130 16368957900530480015 15787744921636149155 2143171955697774598 15629161081750252865 17752918493643616768 5429978943491134678 5950046977963618892 13474873770438030288 10165828453001390075 2654753285455003479 11738091387157124210 11198508212115118088 17914111592041249062 4914158421801597234 4495921733743716653 2990726179007228643 16260178819928872379 10767175541438463061 2629582761480282609 9907706562349004258 7480442064753124817 7128210341161638303 15094991265734639846 6589672919661235155 16783325121789905624 3621505863402937570 15191604322128308278 3536233513671943312 11769413344601748473 7386702365514577247 4835315033636281778 7319609768548408392 945005960079544397 18310556094560420537 11692253685629504191 6737365132571329278 12518666394633828023 725474051435328597 6259533340593780469 5861619382098665327 13579074773436710121 5954968512183653071 9830787279976788642 16618567727960119980 5005381542930760490 15633687647762347475 8132358009183213181 2699347652972213234 6889993105366374363 16810738313412904225 1114832662072922838 14602732594511508002 1726995478151273301 4607502852738702237 11976241043320671799 5430574195979397289 5123117762096113612 5619963964227540947 11533240306385416469 3806936466798587610 16566202236321148053 3453275804471159225 2091234046614014006 15397235474229572449 16507218751823179159 10186120629928304481 18208830637537916518 9157283715937499252 1280241405256672559 7593729210250821405 12771657717450869169 10426850079332349754 10763612805540376420 2848419206513805599 119
next_genome_id: 10100
next_species_id: 162
threshold: 6
innovations:
  next_node: 17
  next_innovation: 37
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 11, 24], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [2, 13, 28], [2, 14, 30], [2, 15, 32], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 9, 20], [3, 12, 26], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 16, 34], [9, 7, 21], [10, 7, 23], [11, 6, 25], [12, 6, 27], [13, 5, 36], [13, 7, 29], [14, 6, 31], [15, 5, 33], [16, 8, 35]]
  splits: [[0, 6, 11], [1, 7, 10], [2, 5, 15], [2, 6, 14], [2, 7, 13], [3, 6, 12], [3, 7, 9], [4, 8, 16]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9963747398724909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5397192623648328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5107905212434192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0095016388308156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6435835357814388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.679334502643239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0082330477507138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6595442703467118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0842853136352773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8584446940513588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3346910547085344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8164102363202628, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4781006673451806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3524814307704716, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.04698618552729994, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15036914579127264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5107905212434192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3842482539615051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5426988484911148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.685929333477846, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4353711277123089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4542693688349986, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.3901282285207465, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6397459369406809, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9242650278285448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39719675314086056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.32370966451168015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4897236105283074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.7666685370414046, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1728958891279757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2426660288526172, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6559011816710056, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9963747398724909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5397192623648328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5107905212434192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0095016388308156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6435835357814388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.679334502643239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0082330477507138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.7605487717927104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6595442703467118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0842853136352773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8584446940513588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3346910547085344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8164102363202628, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4781006673451806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3524814307704716, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8016939551525973, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6870933191898481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15036914579127264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5107905212434192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3842482539615051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6685633683536543, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.679334502643239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0082330477507138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0669123671985516, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31243836936648683, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0842853136352773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3397234755502889, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3346910547085344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1728958891279757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4781006673451806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3524814307704716, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9963747398724909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15036914579127264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5107905212434192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3842482539615051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5426988484911148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.253700767814853, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0082330477507138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6595442703467118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.132569514400666, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4897236105283074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3346910547085344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1728958891279757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4781006673451806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6559011816710056, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6007933038363535, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9963747398724909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5397192623648328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.818109889569858, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.5702398653332934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6435835357814388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.679334502643239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0082330477507138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.34832761987046845, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6595442703467118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.2560011868057332, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9537072146441782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3346910547085344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21018300601609807, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4781006673451806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3524814307704716, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9963747398724909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15036914579127264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.3180808816387122, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0095016388308156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6435835357814388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.679334502643239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4353711277123089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9242650278285448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5292760955331908, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2358938055208575, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3346910547085344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.2783293303919663, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.089740484384649, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6559011816710056, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9963747398724909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15036914579127264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6494712858801247, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.16106774173137295, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.8690757032129378, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0109200103682547, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4353711277123089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.1558408504665092, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6595442703467118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0842853136352773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4897236105283074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3346910547085344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1728958891279757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.963347263288044, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3524814307704716, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9161115896553578, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.028671252555936666, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5107905212434192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8878704401996522, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5426988484911148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9188596029268814, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4353711277123089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.099006430048336, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9242650278285448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3147590913283214, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.023929840318526824, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4897236105283074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1707873724989055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1728958891279757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647157157547519, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6559011816710056, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9544017589668212, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5397192623648328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5107905212434192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0095016388308156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6435835357814388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.679334502643239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0082330477507138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6369602075299664, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0842853136352773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5617819506456598, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8584446940513588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3346910547085344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8164102363202628, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.1886998840956933, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.8449140965953608, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6870933191898481, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15036914579127264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.811953713356532, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3842482539615051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.404767879185647, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.679334502643239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8639601859584296, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5463287555581272, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9242650278285448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39719675314086056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4897236105283074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.1707873724989055, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1728958891279757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647157157547519, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6559011816710056, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9963747398724909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.42561043669013415, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5107905212434192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.0095016388308156, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6435835357814388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.3947013581892787, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0082330477507138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.13396564680548884, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.3644972914515097, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.924863955245719, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0842853136352773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8584446940513588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0836754917659346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8164102363202628, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9093439651762218, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3524814307704716, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.8485634062097551, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.15036914579127264, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5107905212434192, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3842482539615051, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.5426988484911148, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5689466381750128, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.4353711277123089, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20114155133268596, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9242650278285448, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.39719675314086056, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4897236105283074, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9795473983827122, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1728958891279757, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.647157157547519, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6559011816710056, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9963747398724909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5397192623648328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.13808197868487992, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9334824361011449, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6435835357814388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.679334502643239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0082330477507138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6595442703467118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.0842853136352773, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2540632034114974, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8584446940513588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3346910547085344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8164102363202628, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4781006673451806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5885876882611205, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5876350005574492, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9963747398724909, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5397192623648328, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -1.5702162878177295, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9881238041024227, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.6435835357814388, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.679334502643239, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0082330477507138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.6595442703467118, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4044734249341198, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8584446940513588, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4015335761645757, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8164102363202628, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4781006673451806, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.3524814307704716, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.84982445143608, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03376372284092889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22412609523334123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.601480401351854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.23941400100653337, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709344053211407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2122848960785688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26089649737448917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.8683880364518481, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7048217557629597, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 1.4999487055258804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2250558919805507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3059831824219303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5335278603524802, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03376372284092889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1066259110943928, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5139341829003119, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709344053211407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.31055768691654306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26089649737448917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7645025152620446, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7048217557629597, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 0.9954046528044431, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2250558919805507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3059831824219303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4826457031885432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15566199591393967, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03376372284092889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.1114166254295552, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.1504999147599108, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5321472399126683, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709344053211407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.7630815714504646, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26089649737448917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5192362947021161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7048217557629597, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 2.0650394271086285, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2250558919805507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3059831824219303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5657469901844256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03376372284092889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22412609523334123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9571421977177894, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46356351652945915, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.2089511676173543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2122848960785688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.21914927499298142, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5192362947021161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7048217557629597, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 1.204299035609341, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5231518790532377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3059831824219303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7237056329033198, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2877370954861442, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3219362937390806, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03376372284092889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22412609523334123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6987249597383607, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709344053211407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9126316363577137, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26089649737448917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5192362947021161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7048217557629597, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 1.4999487055258804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2250558919805507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3059831824219303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.6536317718517446, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4926854944485037, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.1096315711424157, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.878410920223018, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.4422136264610106, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.287472325365527, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9577343511599475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.0761839666532196, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709344053211407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.856036194479385, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.016862218169386156, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8498851804707259, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5192362947021161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7048217557629597, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 1.4999487055258804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2250558919805507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3059831824219303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4826457031885432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03376372284092889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.04508209551615747, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.16368952166544204, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6281272924052148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709344053211407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05329981941663453, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26089649737448917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5192362947021161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.591486895458724, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 1.4999487055258804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2250558919805507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.78634530181332, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6803421296743465, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03376372284092889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22412609523334123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3217140152332627, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22789452948648226, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2122848960785688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26089649737448917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6356168518887098, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7048217557629597, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 1.2752654611528906, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2250558919805507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.9545790741732336, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4826457031885432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.727107034560049, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03376372284092889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.294463446265445, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.601480401351854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5069874755090793, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2122848960785688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.055852503223592365, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5192362947021161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7048217557629597, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 1.9088882129997786, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.24398853264217424, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3059831824219303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4826457031885432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6136944784662266, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8253598424085019, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.05722955819334259, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22412609523334123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.601480401351854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10168571820479341, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709344053211407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7655656870395635, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.14431686536992633, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5192362947021161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7048217557629597, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 1.4999487055258804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2250558919805507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2099208712299694, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4826457031885432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03376372284092889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.13673952268910847, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.601480401351854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709344053211407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2122848960785688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26089649737448917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5192362947021161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.044981641730093, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 1.0789643903663795, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.5731861887092062, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.285230454820149, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4826457031885432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.1357215980497783, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8779773778355602, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22412609523334123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.601480401351854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3751060878982148, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.118808614451065, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9672570355525959, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.514807719006408, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0000041265362194, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.516308201100136, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 2.341209419640475, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.2250558919805507, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.032753428714075605, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1004385970163506, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.03376372284092889, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22412609523334123, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.601480401351854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0709344053211407, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.2122848960785688, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.26089649737448917, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5192362947021161, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7048217557629597, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 1.4999487055258804, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.545056514103275, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.3059831824219303, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4826457031885432, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.13257666107283828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7513992999154215, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7264183260310622, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5321675045858374, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.32635055556026116, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.46924376223104813, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.07476663249832677, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4631326103228634, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2820388550809845, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6333903340364401, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -5.183369905693269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.218703076416633, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7795661612902756, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -3.4967234321752216, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.4522055142453388, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3885534012825258, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -1.4301280323470178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4012380727263607, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.2492338648233643, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7336185487253482, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.7486653051391228, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7151769099940044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.500609218623015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.005116632699923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7826638088352468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533664469222293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4940231319468744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1883817506032353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0449657700596209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2339588314346295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11851678784860276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2156556962805598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6431946331171011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5222933451158278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20616589149622722, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.17657758401890622, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.4855413076988424, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9416266466329639, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5848758451063842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.005116632699923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7826638088352468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14560755886407772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4940231319468744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.014037069686657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.5137581810817213, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7677590366073694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1469521753196812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.12060552742877853, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6431946331171011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.552033851462225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7364304602948248, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.04384743718857771, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.6663020309602851, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5950910852809077, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.005116632699923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7826638088352468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533664469222293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8517447350205787, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.750482493696081, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.7413503042032419, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2339588314346295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11851678784860276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.12365040536638067, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6431946331171011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7803389141404358, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20616589149622722, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8387382842354676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5848758451063842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9367924107344164, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.101079471283334, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5775861331662049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14560755886407772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4940231319468744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.0827867808382778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0449657700596209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.496257971943677, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11851678784860276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2156556962805598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.30332837568471277, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.34460322977368363, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.005318468419919953, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7151769099940044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.029732286732790936, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.500609218623015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.005116632699923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8200680339545449, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5668381909676523, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533664469222293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3620027860388221, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1883817506032353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0449657700596209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2339588314346295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11851678784860276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2156556962805598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.064202683481866, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5222933451158278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20616589149622722, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7151769099940044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9913877152017898, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.059562380274009286, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0169941856449207, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5775861331662049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533664469222293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4940231319468744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3767255903723865, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0449657700596209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.6626107546025943, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11851678784860276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.3677069987089423, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.040591156512658655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7251881872046342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20616589149622722, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7151769099940044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7918727788873996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5848758451063842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9493485524161117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.8974246409395222, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3807482301402625, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5775861331662049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14560755886407772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4940231319468744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.014037069686657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5794529536767352, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8497787807506656, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1469521753196812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35182445614072266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.040591156512658655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11116155473774375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.33188631004852387, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10036
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7151769099940044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.5626911773251093, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.4266649442410995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6332826795017572, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.012309496769089531, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7826638088352468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533664469222293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.9414117005544975, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1883817506032353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0449657700596209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.088776319140756, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11851678784860276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.08504813238836742, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6431946331171011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.7283811758568326, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20616589149622722, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.1660360613021301, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: cosine}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7151769099940044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.0171771543789907, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6323832109671232, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.500609218623015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9881890560855637, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25879103366219847, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7826638088352468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533664469222293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4940231319468744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1883817506032353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0449657700596209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2339588314346295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.0631677082818557, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2156556962805598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6431946331171011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5222933451158278, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.14697410328294042, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.830179192471833, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10038
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.7151769099940044, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.9369746278418064, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7918727788873996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5848758451063842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.005116632699923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4528686032941484, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14560755886407772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.1229286525926143, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.014037069686657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.165298801496748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8368715341236399, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1469521753196812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2156556962805598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.040591156512658655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.6401291928514722, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21271413786175652, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.6096655710711688, enabled: true}
  - id: 10039
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.10100527273251592, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7918727788873996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.500609218623015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.005116632699923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5775861331662049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.07706885397750197, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4940231319468744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.014037069686657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0449657700596209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.9221986662127497, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7000294395801793, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35182445614072266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.040591156512658655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11116155473774375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21271413786175652, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.11938351848502682, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.1251761475797202, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5848758451063842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9493485524161117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5775861331662049, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14560755886407772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.4940231319468744, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.014037069686657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3257605875010479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7677590366073694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1469521753196812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35182445614072266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.040591156512658655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11116155473774375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21271413786175652, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.8927749755331349, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10041
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9571651775474002, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5848758451063842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.005116632699923, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.3236714955118916, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.6736452607206354, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7826638088352468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.533664469222293, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.12109418484186762, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.014037069686657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.0449657700596209, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.2339588314346295, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.16361082527199594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35182445614072266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6431946331171011, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0474887357320068, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21271413786175652, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10042
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8132305175261324, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 3.9466500730516136, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.7918727788873996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.5848758451063842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.9493485524161117, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.0976802807695276, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.62072783894404, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.14560755886407772, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9156193392690308, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.014037069686657, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.165298801496748, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.7677590366073694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1469521753196812, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.35182445614072266, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.040591156512658655, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.11116155473774375, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.21271413786175652, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.2063301526228651, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10043
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.37481613341813785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.6746394621236886, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.500609218623015, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7197856579297965, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9909945138780072, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7826638088352468, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.8347147133125965, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.03008488284208405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.1883817506032353, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.5453345292287737, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.5783248503211333, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.11851678784860276, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2156556962805598, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6674618742467263, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.15783581315128925, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.20616589149622722, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.251055673366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21556515001184973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8148989431928777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.577458225903693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09858788858561596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.073514244045172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8705992887610492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.850298458231345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.570836221936944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840406376087711, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5277837949198252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.282576503304464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8574436218438517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2580271939835763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6683349247040113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7252562934051305, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.7358084629568364, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 1.726723474637999, enabled: true}
  - id: 10045
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.742899848590614, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6759693307663389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.34151796148028746, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8228764273200784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4641984652064672, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.242981509796774, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.073514244045172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4434675186961063, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 3.438449221644658, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.6193323362648484, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6599461902704704, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5277837949198252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.9763358227911585, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8574436218438517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2580271939835763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6683349247040113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7252562934051305, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.7358084629568364, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 1.726723474637999, enabled: true}
  - id: 10046
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.251055673366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.8747498072143487, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21556515001184973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2428804248649252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.474995852666108, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.0176913013327331, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.991475102188452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8730972903212246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.420659492721608, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.839225159043571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44593835019489847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5277837949198252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.282576503304464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8574436218438517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2580271939835763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0175559007980004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0580665546721646, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.107189012464032, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 2.3822676755398198, enabled: true}
  - id: 10047
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.251055673366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1321762284108081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.6623253304335495, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21556515001184973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0512457337018686, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.816471974965038, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.3995627799399354, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.991475102188452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8730972903212246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.8454072635357108, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.1813602444661737, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.9342006372127905, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.14532886136226253, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.523450118456483, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.893789867543182, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.371394757187322, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8878015015956774, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.2534426743649576, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0580665546721646, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.7358084629568364, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 2.3822676755398198, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.251055673366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1321762284108081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.4869332654624787, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6976833876534927, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21556515001184973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8201849994111483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.577458225903693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20234290356150497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.991475102188452, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.46708757862083106, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.850298458231345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.5360493428767006, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44593835019489847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5277837949198252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.282576503304464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5883751432085331, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2580271939835763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.611342036835086, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0580665546721646, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.7358084629568364, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 2.3822676755398198, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.08819422367967689, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.5450579625881375, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.6759693307663389, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.19301294258512874, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.21556515001184973, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8228764273200784, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.577458225903693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7779864901338818, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.845947017219229, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.04787940196516005, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.850298458231345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.857939931100994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44593835019489847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5277837949198252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.464997127949842, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.9669138776853037, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2580271939835763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.2526577966758845, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0580665546721646, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.7358084629568364, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 1.726723474637999, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30780448303528846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.12256609128430851, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5140198735525149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.2428804248649252, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.577458225903693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9959730262007975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.49767091086119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8730972903212246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.850298458231345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.839225159043571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17088104862387216, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6190743584486371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8277521129568636, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.874293305444975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2580271939835763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0175559007980004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0580665546721646, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.43605411293668406, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 1.726723474637999, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.251055673366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1321762284108081, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6527361067831702, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.323014690716616, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8201849994111483, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.577458225903693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.20234290356150497, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.392648899094539, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.8730972903212246, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.850298458231345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.857939931100994, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44593835019489847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.16584292321404087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.15868060292054897, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.8574436218438517, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2580271939835763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0175559007980004, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0580665546721646, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.7358084629568364, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 2.3822676755398198, enabled: true}
  - id: 10052
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: identity}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.251055673366057, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7105061917503667, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.528840736431182, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.8148989431928777, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.577458225903693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09858788858561596, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.073514244045172, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.8705992887610492, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.850298458231345, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.570836221936944, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5840406376087711, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5277837949198252, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.282576503304464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.084185029838452, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.45665349938959143, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6683349247040113, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.7252562934051305, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.7358084629568364, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 1.6871497580156962, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.30780448303528846, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5140198735525149, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7173687776906658, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.577458225903693, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9959730262007975, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.49767091086119, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.41465092885868965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.804576799705008, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.839225159043571, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2113815796285197, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.0541269016400423, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6190743584486371, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.282576503304464, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.874293305444975, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2580271939835763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0251136431413748, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0580665546721646, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.7358084629568364, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 1.726723474637999, enabled: true}
  - id: 10054
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9959394328951081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30435571878606865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.963653161902085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9109023431039782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.748877570485562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40940557131645194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408191720353219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2942124779016282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6575194597550735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7318711577948744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43915045500067995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.655545744739907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.226765826141812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8726130279501598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2392418521542887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2664257788441797, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5336285692018543, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5508476611911777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5254458069605987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.014984179347979, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9959394328951081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.2377389837354053, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.963653161902085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9109023431039782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.3070310198958155, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40940557131645194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408191720353219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.5569641999412982, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9962432492148703, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7318711577948744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43915045500067995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.5382297523117758, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.65519677317024, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8726130279501598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2392418521542887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2743789724081647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3639520673074688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5508476611911777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5254458069605987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.014984179347979, enabled: true}
  - id: 10056
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9959394328951081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30435571878606865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.963653161902085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9109023431039782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.570951840662934, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40940557131645194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408191720353219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7394759691170865, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.32981051928316746, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.24059976301330632, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43915045500067995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5836114157510008, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7064641373860496, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8726130279501598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.313864999992387, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.189774095741781, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3639520673074688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9817260559458076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5254458069605987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.014984179347979, enabled: true}
  - id: 10057
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9959394328951081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30435571878606865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.963653161902085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9109023431039782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.519247817457435, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40940557131645194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408191720353219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.934381500806921, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6575194597550735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7318711577948744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43915045500067995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.655545744739907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.226765826141812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3661149059889064, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2392418521542887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2743789724081647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3639520673074688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.23746477256530668, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5254458069605987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 2.9323514602797482, enabled: true}
  - id: 10058
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9128465698258676, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30435571878606865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.963653161902085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9109023431039782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.748877570485562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40940557131645194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408191720353219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.10178329364319416, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6575194597550735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.14102430030267255, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43915045500067995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.655545744739907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.226765826141812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8726130279501598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2201657768846081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2743789724081647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3639520673074688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5508476611911777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.1068014922944522, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.014984179347979, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9959394328951081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.029323396252068923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.963653161902085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9109023431039782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.748877570485562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40940557131645194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408191720353219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2942124779016282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6575194597550735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7318711577948744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43915045500067995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.655545744739907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.226765826141812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8726130279501598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2392418521542887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2743789724081647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3639520673074688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6684684158708749, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2482127647352081, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.014984179347979, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9959394328951081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30435571878606865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.963653161902085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9109023431039782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.674090005241226, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40940557131645194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408191720353219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2942124779016282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1456591284537174, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7318711577948744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43915045500067995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.655545744739907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.226765826141812, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8726130279501598, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2392418521542887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2743789724081647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3639520673074688, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5508476611911777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5254458069605987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.014984179347979, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.9959394328951081, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30435571878606865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.6251770544380895, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9109023431039782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.748877570485562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40940557131645194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.408191720353219, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.4113796814117332, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6575194597550735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.7318711577948744, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5412816787297553, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.655545744739907, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7641572240139474, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.3392233271841999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2392418521542887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.2743789724081647, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.646758388948847, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.41235387964896525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.3001432432684812, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.014984179347979, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.8449525473564303, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.30435571878606865, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.963653161902085, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9109023431039782, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 3.748877570485562, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.40940557131645194, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.9520659838696273, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.2942124779016282, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6575194597550735, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.9830853815965934, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.43915045500067995, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.6903825234976605, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7201397079315526, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.1682341933384424, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.2392418521542887, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.879267024438554, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3206226425541852, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5508476611911777, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.5254458069605987, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 3.014984179347979, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.2568526410676286, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3338336238583954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -1.0964672174392236, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.23824268574969265, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.737591788926311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.27636045164253786, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09500369988672208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7840674011443258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.996317451772436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11339785078023656, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8605082111956538, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3171899875987472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.102899784345926, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 0.601590085838335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1136057604198877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -2.858514136498493, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.573415523860312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15962582879745116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.027278900400150005, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.8147701153395532, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.8329480676996348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.27279836380541406, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9460285970477039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.3719123314866195, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.20300812591145906, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09500369988672208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7840674011443258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.996317451772436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08621727504550386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.29284778025227465, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3171899875987472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.102899784345926, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 0.601590085838335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1136057604198877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.801104151122423, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.573415523860312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15962582879745116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.941894610008495, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.027278900400150005, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8025155582610555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3338336238583954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5740450014002252, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9460285970477039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.737591788926311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7139509469505573, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.4716802633831474, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5502539175044063, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08621727504550386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8592847611216968, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.0887624421973405, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.102899784345926, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 0.03836604033379121, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1136057604198877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.478196173104937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.573415523860312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15962582879745116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0784694015448082, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8025155582610555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.779789587286782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22884596759620462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9460285970477039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.737591788926311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09500369988672208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7840674011443258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.996317451772436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08621727504550386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8318189306512727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.16865435389703376, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.415743726861129, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 0.601590085838335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.3010056744766243, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.54595551446324, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.573415523860312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.497766944667842, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.34313231578398234, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8025155582610555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3338336238583954, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22884596759620462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9460285970477039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.605488347127636, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.16254897670167992, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.314307214513318, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.996317451772436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4101478512287863, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8318189306512727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3171899875987472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.102899784345926, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: -0.12724765299132434, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8478759508073264, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.478196173104937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2151018474897473, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.15962582879745116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.027278900400150005, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.8025155582610555, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.7314129283914346, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.22884596759620462, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.9460285970477039, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 4.737591788926311, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.09500369988672208, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.7840674011443258, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.996317451772436, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.08621727504550386, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.8318189306512727, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.3171899875987472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.102899784345926, enabled: false}
      - {innovation: 13, source: 3, target: 7, weight: 0.601590085838335, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.1136057604198877, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -3.478196173104937, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.573415523860312, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.041969356308196204, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.027278900400150005, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6186023471150304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7193750310902203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.244444536586633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09749493259373504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.523714664081306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.372527199757203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47300319896775644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6292966278545555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5466642041982475, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.377582063897837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8371076203462426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.20318610568420864, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7193750310902203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.244444536586633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.25535981539071373, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.523714664081306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.668171133494028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.4157844203240337, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40281840599679425, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6292966278545555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.585714392447303, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07105181002861571, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9592193324877922, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.6150825013617316, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.11069577045720419, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.3971403137016585, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7193750310902203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.244444536586633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09749493259373504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.522889982238093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8054490439469753, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.2104701059007095, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.07128867779696635, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8595845874884189, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.7009872080280015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47300319896775644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6292966278545555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7918608154511195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.48979486200277067, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9946463354805637, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5466642041982475, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4246521873784097, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.8238537131508656, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.696011367218976, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.244444536586633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09749493259373504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.523714664081306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.372527199757203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -2.089186076430942, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5124980296506694, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8113461001414708, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2934975015873444, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.9994562822570617, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.377582063897837, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41031188787591294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.0686596588126664, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6599633023254456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09749493259373504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.522889982238093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.38049543924943946, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 5.000488687565402, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.9956927174035373, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.7009872080280015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6322200790760928, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9145488917272262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -2.6099184913381066, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.7050786656520871, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6186023471150304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.7079305998616973, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.6536499302843239, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.244444536586633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.2156586458030494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.523714664081306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.372527199757203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.2755370254120941, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6292966278545555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2801647117556376, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.8570687727632875, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6186023471150304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 2.5958675645511717, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.244444536586633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09749493259373504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.523714664081306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.40802281915583916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.372527199757203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.54879911033749, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.9271350674243224, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.18305690211167, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47300319896775644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6292966278545555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5466642041982475, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6186023471150304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8984085463964527, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7193750310902203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.244444536586633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.43823011404575835, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.523714664081306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.5026713770109111, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.372527199757203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.7532537427516504, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.366980695889594, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28302898803346577, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0891240513292999, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5172737087648744, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.324038435695054, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5466642041982475, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sine}
      - {id: 13, kind: hidden, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6804658378779658, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8371076203462426, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.41031188787591294, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7193750310902203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6599633023254456, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.22161735433929863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.012522022131893018, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 3.522889982238093, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.11828562953133714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.668171133494028, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8920021168937382, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -2.6412231233400907, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.8595845874884189, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.7009872080280015, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8062836670854638, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9145488917272262, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7918608154511195, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.07105181002861571, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.9946463354805637, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -2.6750214223849116, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.6186023471150304, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.7132437445908755, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7193750310902203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.00957368581771223, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.09749493259373504, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.523714664081306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.372527199757203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7426850738838966, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47300319896775644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6292966278545555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.4793170453614453, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.2356009840606239, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.5712786174414408, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -2.221164858722892, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.7193750310902203, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.244444536586633, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.1306331492171936, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5386658243870033, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 2.523714664081306, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 4.372527199757203, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 2.687438735087571, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.34946327742038275, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.6292966278545555, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.37628603096459684, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5466642041982475, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4569290682969591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0598385764160878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.755452433581254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8613894913837499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.075396810436276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4630057844049744, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7403426095804433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48264473532521324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273262509175825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9508429775458578, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47300319896775644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.029733885153718526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.6211175347116644, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.619488278882123, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.30793658681400504, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23860416261007322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8260498940041368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.39064166788977156, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.8165116666201998, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4654536670438397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273262509175825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0761670039376285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.029378530932162694, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 4.010074270316427, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.0805756132746538, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.029733885153718526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.10321252226710009, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.02441778783509438, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4569290682969591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.4585056084142227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.358090206223219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23860416261007322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.8260498940041368, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9953560905182677, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7643715239517688, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4654536670438397, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273262509175825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.0761670039376285, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3972476129319822, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.3354734494522429, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.8367914413777164, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4650186755520644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.029733885153718526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.6211175347116644, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.02441778783509438, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4569290682969591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0598385764160878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.755452433581254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8613894913837499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.075396810436276, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18177234256194635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7403426095804433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48264473532521324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273262509175825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8827989613096483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4675906808407537, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.04013938347791668, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.2759748304031877, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.314654213765145, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.6211175347116644, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4569290682969591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.0598385764160878, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8613894913837499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.438943472633348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.18177234256194635, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7403426095804433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48264473532521324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4373505905477384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273262509175825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.9508429775458578, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47300319896775644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.029733885153718526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1850726132774757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6800859863746942, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.6211175347116644, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.39996869629500464, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -1.3097924025854273, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8613894913837499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.775608940125823, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.1651307589483355, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48264473532521324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1913748575529588, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8730521542958072, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11475725683442017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.4561380555406287, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.105811461494087, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.09835311271798264, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.16590688477552185, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.9957747672788588, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.004472694438705557, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.0163940609779014, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.44087669661199347, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.9474964249989849, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4569290682969591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.8459559635011875, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.298388594868024, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.23860416261007322, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.8100784880557519, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.27409894764990594, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7403426095804433, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48264473532521324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.8273262509175825, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.11475725683442017, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.13560090451888263, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.1961531787448882, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.286375379111929, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -2.074103600228777, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.02441778783509438, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4569290682969591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8613894913837499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.438943472633348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.2728242010979429, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9834374971897594, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48264473532521324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4373505905477384, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.6208465009848186, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6953943360218782, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.47300319896775644, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.029733885153718526, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.8739702991749778, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.1850726132774757, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -4.3296578148407745, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.5391327488239082, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -1.4569290682969591, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.5920479761564403, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.755452433581254, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.8080367752918233, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8613894913837499, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.438943472633348, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.5731975540663689, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7603296193780336, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.48264473532521324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0008697196617611924, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8827989613096483, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.2202738996457103, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8750293261658388, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6453138333052394, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -1.0507380965438406, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.188825289737073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3527971798451978, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3058575733813677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.454213306036041, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524774436372918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.149875234309671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.5351420842578856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1371315468487269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.3092644947838734, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2238833746068964, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8063259438159804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.010221476575113214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.0201218889551256, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.740648102129688, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409148084531658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: 0.5619953482247919, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.188825289737073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3058575733813677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.086921941233064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524774436372918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3902161374402384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2988629974847279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1371315468487269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.2184392751094064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1787788639661327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 1.3114130552866794, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.40098061747151603, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.063009113030785, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.859117738321297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409148084531658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: 0.5619953482247919, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.188825289737073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.005909112314359866, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9181775265010139, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.63253982670186, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524774436372918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3902161374402384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.3830864223624104, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.1515832765176084, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.836759176657718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4204928240818429, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.8233918831733689, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8063259438159804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.010221476575113214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7944783527175001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.859117738321297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409148084531658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: 0.5619953482247919, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.188825289737073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6751466949118223, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5321995821398842, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.3345595873981695, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524774436372918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3902161374402384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2988629974847279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.0929761845755583, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -2.2338728727961206, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1787788639661327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8063259438159804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.010221476575113214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7944783527175001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.859117738321297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409148084531658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -3.1117574635047407, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: 0.5619953482247919, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.188825289737073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8255554030347677, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.7591027090194417, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.40885332321633516, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.086921941233064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524774436372918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3902161374402384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2988629974847279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.441572828991438, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.836759176657718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1787788639661327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.3263226738254327, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.010221476575113214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7944783527175001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.859117738321297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7371319960734412, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: 0.5619953482247919, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5551718018672944, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.1950532249264094, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.16800854553169164, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.7833336154595245, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.1169983305589513, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3902161374402384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.34145793970604, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.5497893919534185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.836759176657718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.6199849530689655, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.28554985448103554, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8063259438159804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.010221476575113214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7944783527175001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.485422015760154, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409148084531658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: 0.5619953482247919, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.331256716631855, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.19284262777561062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4112803029344987, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.4688293963556453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3902161374402384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1457065128546782, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.3050064770516185, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.8436498565240413, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1787788639661327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8063259438159804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.010221476575113214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 2.1466784547399924, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.859117738321297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409148084531658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: 0.5619953482247919, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.484488718695494, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.9301948189546083, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.5153652416563927, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.086921941233064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524774436372918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3902161374402384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2988629974847279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1371315468487269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.836759176657718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1787788639661327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.10520943207190753, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8063259438159804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.010221476575113214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7944783527175001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.859117738321297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409148084531658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: 0.026843655838772906, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.188825289737073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0224670281395545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3058575733813677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.1438897630338425, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.4219935360965894, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.1062869231820267, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.6420629461247505, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.4428667587284938, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.836759176657718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1787788639661327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.6580227099670862, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8063259438159804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.010221476575113214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7944783527175001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.859117738321297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409148084531658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: 0.5619953482247919, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sigmoid}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.188825289737073, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.1264672142347751, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.733352871015756, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.086921941233064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524774436372918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9728101111796543, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.2988629974847279, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 2.0180841640926834, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.836759176657718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 2.0115002095647823, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8063259438159804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.010221476575113214, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7944783527175001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.859117738321297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.7409148084531658, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: -0.2380608529928827, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 1.185620105654091, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: cosine}
      - {id: 8, kind: output, activation: sigmoid}
      - {id: 13, kind: hidden, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0881526421036145, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.11168837576541, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.20077418979154074, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3058575733813677, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 2.086921941233064, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.6524774436372918, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3902161374402384, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7607953780485004, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.1371315468487269, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 2.0542213083152787, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -1.836759176657718, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.1787788639661327, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.8063259438159804, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.2191950777241869, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.7944783527175001, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.859117738321297, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2718624396924851, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
      - {innovation: 28, source: 2, target: 13, weight: 0.5619953482247919, enabled: true}
      - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
species:
  - id: 0
    best_fitness: 10
    last_improved: 4
    created: 0
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10009, 10010, 10011, 10012, 10013, 10014]
    representative:
      id: 9905
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.3738230250661163, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9963747398724909, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9690459631420253, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.6075516771483006, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -1.0095016388308156, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.6435835357814388, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.679334502643239, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.9570665503769622, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.04048171671333248, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.6595442703467118, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.0842853136352773, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.236062699369535, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.2653155335193085, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3346910547085344, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.8164102363202628, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4781006673451806, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.3524814307704716, enabled: true}
  - id: 109
    best_fitness: 10
    last_improved: 94
    created: 75
    members: [10015, 10016, 10017, 10018, 10019, 10020, 10021, 10022, 10023, 10024, 10025, 10027]
    representative:
      id: 9910
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -3.1474389481603473, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.12939959677933, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.08646336548762029, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -1.661009030105892, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.04248427534602084, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7979998622959261, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.2078940200268287, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0709344053211407, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.007801791488268206, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.6929068502198289, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.33107525740233457, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.235009012114543, enabled: false}
        - {innovation: 13, source: 3, target: 7, weight: 1.4999487055258804, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.7358986558930886, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.6107987180341556, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8668438415709819, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.8895834831666727, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.896922432670077, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.4401687700638561, enabled: true}
  - id: 112
    best_fitness: 8.32894891315426
    last_improved: 86
    created: 76
    members: [10028]
    representative:
      id: 9916
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sine}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: gaussian}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.7513992999154215, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.6299783241056673, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.8656352398749814, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6129647589690849, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.46924376223104813, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.07476663249832677, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.4631326103228634, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.2820388550809845, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6333903340364401, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -5.183369905693269, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 3.4645920037908415, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.24026054602386515, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -3.4967234321752216, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.4522055142453388, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.3885534012825258, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -1.4301280323470178, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.0600393830917147, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2492338648233643, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.7336185487253482, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8504234410425489, enabled: true}
  - id: 128
    best_fitness: 8.375803246125079
    last_improved: 95
    created: 83
    members: [10029, 10030, 10031, 10032, 10033, 10035, 10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043]
    representative:
      id: 9936
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: cosine}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: identity}
        - {id: 13, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7151769099940044, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3189464865552551, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.6594656755996495, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.6530601996653267, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.500609218623015, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.9493485524161117, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.398283716491584, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.2260190090712006, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.14560755886407772, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4940231319468744, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0449657700596209, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.4570810659564666, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9039879453611506, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5701034252943351, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.26632868019725575, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.31807761254545275, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.10082450958288233, enabled: true}
        - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
        - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 132
    best_fitness: 10
    last_improved: 92
    created: 85
    members: [10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053]
    representative:
      id: 9982
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 13, kind: hidden, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.251055673366057, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.925645415863393, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.0689836067130234, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.7155688749847159, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.3055533638356118, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.6350104067245987, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.0176913013327331, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.991475102188452, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.8730972903212246, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 2.850298458231345, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.839225159043571, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.44593835019489847, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5277837949198252, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 1.282576503304464, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.8574436218438517, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.2580271939835763, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0175559007980004, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.0580665546721646, enabled: true}
        - {innovation: 28, source: 2, target: 13, weight: -0.7358084629568364, enabled: true}
        - {innovation: 29, source: 13, target: 7, weight: 1.726723474637999, enabled: true}
  - id: 139
    best_fitness: 8.375803246125079
    last_improved: 90
    created: 89
    members: [10054, 10055, 10056, 10057, 10058, 10059, 10060, 10061, 10062]
    representative:
      id: 9931
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.0854134065562662, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.6155843561743531, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.963653161902085, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 1.9109023431039782, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 3.9924340424277722, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.40940557131645194, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.9498426577959114, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.2179915450772606, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.6575194597550735, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.61658441951904, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.43915045500067995, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.11958693192435457, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.226765826141812, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 0.8128088545645843, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 1.2392418521542887, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -2.2743789724081647, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.3639520673074688, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.2438956652148199, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.5254458069605987, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 3.014984179347979, enabled: true}
  - id: 149
    best_fitness: 7.093402907594505
    last_improved: 97
    created: 97
    members: [10063, 10064, 10065, 10066, 10067, 10068]
    representative:
      id: 9940
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.8025155582610555, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -1.3338336238583954, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.22884596759620462, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.9460285970477039, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 4.737591788926311, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.09500369988672208, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.7840674011443258, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -1.996317451772436, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.08621727504550386, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.8318189306512727, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.3171899875987472, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -2.102899784345926, enabled: false}
        - {innovation: 13, source: 3, target: 7, weight: 0.601590085838335, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 2.1136057604198877, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -3.478196173104937, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.573415523860312, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.15962582879745116, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.027278900400150005, enabled: true}
  - id: 150
    best_fitness: 8.375803246125079
    last_improved: 97
    created: 97
    members: [10069, 10070, 10071, 10073, 10074, 10075, 10077, 10079]
    representative:
      id: 9947
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sine}
        - {id: 13, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.377582063897837, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9248280967858021, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.8546491838558783, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.41031188787591294, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7193750310902203, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.701091630309519, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.12154985462949763, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -1.058731215956353, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 3.0396087586822924, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.21030740284718602, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 5.036548745868961, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.2460244146250772, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.3615886052713515, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 4.267223067211764, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8388937566767083, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -2.175445308551574, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.7918608154511195, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.07105181002861571, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.693646750637126, enabled: true}
        - {innovation: 28, source: 2, target: 13, weight: -3.012214099651248, enabled: true}
        - {innovation: 29, source: 13, target: 7, weight: 0.2892456336892814, enabled: true}
  - id: 152
    best_fitness: 6.214105103899563
    last_improved: 99
    created: 98
    members: [10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088]
    representative:
      id: 9963
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 13, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.4569290682969591, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8613894913837499, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 4.075396810436276, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.7403426095804433, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.6977505636329145, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.8273262509175825, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -0.39020396238527466, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3759886793806337, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.584511705164187, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.47300319896775644, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.029733885153718526, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.12523339174609044, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
        - {innovation: 28, source: 2, target: 13, weight: -1.6211175347116644, enabled: true}
        - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 155
    best_fitness: 6.001013217768139
    last_improved: 99
    created: 99
    members: [10089, 10090, 10091, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9927
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: sigmoid}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 13, kind: hidden, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.188825289737073, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.4290526685673315, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.5472446508200668, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.116828939985818, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3058575733813677, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 2.086921941233064, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.6524774436372918, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3902161374402384, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.2988629974847279, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.1371315468487269, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 1.999867070534115, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.836759176657718, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.1787788639661327, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -0.48661777401782025, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.8063259438159804, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.010221476575113214, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 1.7944783527175001, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 2.859117738321297, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7409148084531658, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -2.169538714805705, enabled: true}
        - {innovation: 28, source: 2, target: 13, weight: 0.5619953482247919, enabled: true}
        - {innovation: 29, source: 13, target: 7, weight: 0.8297661694109955, enabled: true}
  - id: 157
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10008]
    representative:
      id: 10008
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: cosine}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.7444214163723317, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.9161115896553578, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.028671252555936666, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.5107905212434192, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8878704401996522, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.5426988484911148, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.9188596029268814, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.4353711277123089, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.9993808600061187, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11890005522368523, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.6893335616060849, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 1.099006430048336, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9242650278285448, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.3147590913283214, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.023929840318526824, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4897236105283074, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.1707873724989055, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -1.1728958891279757, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.647157157547519, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6559011816710056, enabled: true}
  - id: 158
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10026]
    representative:
      id: 10026
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: identity}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: gaussian}
        - {id: 3, kind: input, activation: identity}
        - {id: 4, kind: input, activation: cosine}
        - {id: 5, kind: output, activation: cosine}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -2.4738758718479996, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8779773778355602, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.22412609523334123, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.601480401351854, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.3751060878982148, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.10129039163659215, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.5053911821159756, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.118808614451065, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.9672570355525959, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.514807719006408, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.436517576319301, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.0000041265362194, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.516308201100136, enabled: false}
        - {innovation: 13, source: 3, target: 7, weight: 2.341209419640475, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.2250558919805507, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.032753428714075605, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.1004385970163506, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.8583244392411089, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.9075226514728969, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.10831508639231086, enabled: true}
  - id: 159
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10034]
    representative:
      id: 10034
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 13, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.7151769099940044, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 1.3060732694164074, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9913877152017898, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.059562380274009286, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.0169941856449207, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.2956116163300113, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.12351224928877656, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 1.9169779776081015, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5775861331662049, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.533664469222293, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.4940231319468744, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.3767255903723865, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.0449657700596209, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 0.6626107546025943, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.11851678784860276, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.3677069987089423, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.040591156512658655, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.7251881872046342, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.20616589149622722, enabled: true}
        - {innovation: 28, source: 2, target: 13, weight: -1.5566907887655088, enabled: true}
        - {innovation: 29, source: 13, target: 7, weight: -0.060458188420994485, enabled: true}
  - id: 160
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10072]
    representative:
      id: 10072
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: gaussian}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 13, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -0.4246521873784097, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.9563246158103361, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: -0.8238537131508656, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.696011367218976, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.244444536586633, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.09749493259373504, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.523714664081306, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.11839664016978313, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.372527199757203, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9721512724867676, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -2.089186076430942, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.5124980296506694, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.8113461001414708, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -1.2934975015873444, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.762864193020227, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -0.09308177103733489, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -3.7854900043002946, enabled: true}
        - {innovation: 28, source: 2, target: 13, weight: -0.9994562822570617, enabled: true}
        - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
  - id: 161
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10076, 10078]
    representative:
      id: 10076
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: cosine}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: identity}
        - {id: 5, kind: output, activation: sine}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sine}
        - {id: 8, kind: output, activation: sigmoid}
        - {id: 13, kind: hidden, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: -1.6186023471150304, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: -0.8984085463964527, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.9353115178867561, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 0.3303260114430333, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.7193750310902203, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.244444536586633, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.4050707346253911, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.43823011404575835, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 2.523714664081306, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.5026713770109111, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 4.372527199757203, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: -1.9376596763847418, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -1.7532537427516504, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: -1.2947923181830634, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: 3.364498979004652, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.366980695889594, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.28302898803346577, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.0891240513292999, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.5172737087648744, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -4.324038435695054, enabled: true}
        - {innovation: 28, source: 2, target: 13, weight: -1.5466642041982475, enabled: true}
        - {innovation: 29, source: 13, target: 7, weight: 0.1978149884064202, enabled: true}
champion:
  fitness: 10
  generation: 3
  genome:
    id: 392
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.347978305315745, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.13195319924081717, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.21938488108245102, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.3763904640295883, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.20125873461768995, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3199035979209477, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5145069903757692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.7434416655069231, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.05684398159840784, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2801191406673721, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2351334445905648, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.7368596004662358, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.03866755432028879, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.09350891239778569, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.3134949672038245, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5762760460943347, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9008656203613381, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.8572329377886718, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.10598363137593725, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3102201672494209, enabled: true}
history:
  - [0, 0.002245318478552967, 2.2453254698992332e-05, 0.00022340636082074939, 0, 5, 4, 6, 20, 0]
  - [1, 0.005802696575057251, 9.574337218024811e-05, 0.0006208187592314403, 0, 149, 6, 6, 20, 0]
  - [2, 6.331193805487515, 0.13139920585291576, 0.8449273959738638, 0, 255, 7, 6, 20, 0]
  - [3, 10, 0.6406891582738854, 1.7555546602888892, 0, 392, 5, 6, 20, 0]
  - [4, 10, 0.6299356212127853, 1.7883585243651743, 0, 408, 5, 6, 20, 0]
  - [5, 10, 0.6954383893149431, 2.1811200351359568, 0, 500, 3, 6, 20, 0]
  - [6, 10, 0.47127839847553415, 1.340650373030682, 0, 600, 3, 6, 20, 0]
  - [7, 10, 0.47457386163650606, 1.3486049034250676, 0, 700, 3, 6, 20.01, 0.01]
  - [8, 10, 1.0458585024781664, 2.121106791525627, 0, 800, 3, 6, 20, 0]
  - [9, 10, 1.148056625282222, 2.4020208813159813, 0, 900, 3, 6, 20, 0]
  - [10, 10, 1.1022026744076234, 2.4269004727180095, 0, 1000, 4, 6, 20, 0]
  - [11, 10, 0.8557507949691951, 2.09785926052487, 0, 1100, 4, 6, 20.01, 0.01]
  - [12, 10, 1.0124906217463896, 2.035987505574661, 0, 1259, 7, 6, 20, 0]
  - [13, 10, 1.3374525618903572, 2.5416406779240153, 0, 1300, 5, 6, 20, 0]
  - [14, 10, 1.2016507006753328, 2.3998288324367567, 0, 1400, 7, 6, 20, 0]
  - [15, 10, 1.944305655441413, 2.946745822233266, 0, 1500, 7, 6, 20, 0]
  - [16, 10, 1.8389414302009512, 2.835236198723652, 0, 1600, 9, 6, 20, 0]
  - [17, 10, 1.57931738854326, 2.6461466474811868, 0, 1751, 7, 6, 20, 0]
  - [18, 10, 1.585847358565086, 2.649371761868787, 0, 1847, 5, 6, 20.01, 0.01]
  - [19, 10, 1.24513789430979, 2.192084529192604, 0, 1900, 8, 6, 20, 0]
  - [20, 10, 1.3489448047325228, 2.5502819531978895, 0, 2000, 9, 6, 20, 0]
  - [21, 10, 1.4913297424472567, 2.6540472369466928, 0, 2100, 8, 6, 20, 0]
  - [22, 10, 1.3934478481857013, 2.4437156255471644, 0, 2200, 9, 6, 20, 0]
  - [23, 10, 1.974640830592664, 3.01755120838099, 0, 2300, 9, 6, 20, 0]
  - [24, 10, 1.8562442298599153, 2.7648609976619967, 0, 2400, 8, 6, 20.01, 0.01]
  - [25, 10, 2.0671695549788067, 3.071739052425078, 0, 2500, 9, 6, 20, 0]
  - [26, 10, 2.2954891084105666, 3.138816116508212, 0, 2600, 7, 6, 20, 0]
  - [27, 10, 2.322130292004692, 3.146248033400852, 0, 2700, 7, 6, 20, 0]
  - [28, 10, 2.0698179731088104, 2.9061021788402948, 0, 2800, 7, 6, 20, 0]
  - [29, 10, 1.6427884206283314, 2.6072654701501947, 0, 2900, 10, 6, 20, 0]
  - [30, 10, 1.6259601660643492, 2.7279314908780217, 0, 3000, 8, 6, 20, 0]
  - [31, 10, 1.7163687137242705, 2.8819004421633108, 0, 3100, 10, 6, 20, 0]
  - [32, 10, 1.8751615247063205, 2.9161731227379764, 0, 3200, 8, 6, 20, 0]
  - [33, 10, 2.6834838022448833, 3.2779586037899686, 0, 3300, 8, 6, 20, 0]
  - [34, 10, 1.890014537141527, 2.796563209028573, 0, 3400, 8, 6, 20, 0]
  - [35, 10, 1.8471307706856799, 2.922829992754527, 0, 3500, 7, 6, 20, 0]
  - [36, 10, 1.7137543885228697, 2.921551000650794, 0, 3600, 8, 6, 20, 0]
  - [37, 10, 1.8134163341271934, 2.8477782406089376, 0, 3700, 8, 6, 20, 0]
  - [38, 10, 1.7452836363637625, 3.002148514111256, 0, 3800, 7, 6, 20.02, 0.02]
  - [39, 10, 1.4818077499047069, 2.832459485475486, 0, 3900, 7, 6, 20.01, 0.01]
  - [40, 10, 1.3153699020480474, 2.4983992512409836, 0, 4000, 10, 6, 20.01, 0.02]
  - [41, 10, 2.175898986792126, 3.1303117547254313, 0, 4100, 5, 6, 20, 0]
  - [42, 10, 1.8136843631263388, 2.8280722545722576, 0, 4200, 5, 6, 20, 0]
  - [43, 10, 1.3243842709039058, 2.5635776948562445, 0, 4300, 7, 6, 20, 0]
  - [44, 10, 0.9231847098198557, 2.2867850991217606, 0, 4400, 8, 6, 20, 0]
  - [45, 10, 1.623814432394144, 2.5045132899796947, 0, 4500, 5, 6, 20, 0]
  - [46, 10, 1.418968835088544, 2.4380776683422023, 0, 4600, 4, 6, 20, 0]
  - [47, 10, 0.7442803482578896, 2.049997449585684, 0, 4700, 4, 6, 20, 0]
  - [48, 10, 1.0329159010842563, 2.3365401808925, 0, 4800, 7, 6, 20, 0]
  - [49, 10, 1.6051119127477136, 2.4528219451546565, 0, 4900, 7, 6, 20.01, 0.01]
  - [50, 10, 1.8517760185738263, 2.715843901129496, 0, 5000, 5, 6, 20.25, 0.25]
  - [51, 10, 1.6774291476268826, 2.7337091970482903, 0, 5100, 9, 6, 20.2, 0.24]
  - [52, 10, 1.3508184810022654, 2.3843818381236277, 0, 5200, 9, 6, 20.15, 0.19]
  - [53, 10, 1.3016711664537448, 2.4090431050015892, 0, 5300, 8, 6, 20.1, 0.12]
  - [54, 10, 2.0728672512374513, 2.8446103024252785, 0, 5400, 6, 6, 19.62, 0.06]
  - [55, 10, 1.7684058205070428, 2.6850009796780947, 0, 5500, 6, 6, 20.14, 0.2]
  - [56, 10, 1.713773608617972, 2.5514999800598726, 0, 5600, 5, 6, 20.05, 0.21]
  - [57, 10, 1.6219548868611762, 2.407108477851794, 0, 5700, 7, 6, 20.12, 0.27]
  - [58, 10, 1.5345695182550536, 2.4466617391810974, 0, 5800, 8, 6, 20.51, 0.39]
  - [59, 10, 1.914418338186916, 2.673960407822704, 0, 5900, 10, 6, 20.19, 0.2]
  - [60, 10, 2.305694264363284, 2.894482998463289, 0, 6000, 11, 6, 20.22, 0.21]
  - [61, 10, 1.8875780893675158, 2.544293989975423, 0, 6100, 13, 6, 20.5, 0.32]
  - [62, 10, 1.4407543568781045, 2.4176101886218664, 0, 6200, 10, 6, 20.06, 0.19]
  - [63, 10, 1.7777227715458293, 2.4516358255159303, 0, 6300, 11, 6, 20.13, 0.24]
  - [64, 10, 1.8548714846944678, 2.6890199646925703, 0, 6400, 13, 6, 20.16, 0.23]
  - [65, 10, 2.1543057472970677, 2.8031451224163084, 0, 6500, 12, 6, 20.46, 0.27]
  - [66, 10, 2.414870855371044, 3.075479228540005, 0, 6600, 10, 6, 20.33, 0.27]
  - [67, 10, 2.3558907511687797, 3.2005826398978967, 0, 6700, 9, 6, 20.24, 0.21]
  - [68, 10, 2.401501145218579, 3.0597697843775826, 0, 6800, 7, 6, 19.98, 0.17]
  - [69, 10, 1.9062201804350638, 2.8309051438956794, 0, 6900, 7, 6, 20.51, 0.31]
  - [70, 10, 1.727034794460885, 2.671274530927924, 0, 7000, 10, 6, 20.51, 0.3]
  - [71, 10, 2.09910829137453, 2.862205195894903, 0, 7100, 8, 6, 20.43, 0.26]
  - [72, 10, 2.141506257307434, 3.1149782960824726, 0, 7200, 10, 6, 20.23, 0.2]
  - [73, 10, 2.365621812638429, 2.932702087991964, 0, 7300, 10, 6, 20.56, 0.35]
  - [74, 10, 1.958755529173469, 2.955934411609918, 0, 7400, 10, 6, 20.12, 0.17]
  - [75, 10, 1.7416558655472303, 2.811263787184004, 0, 7500, 15, 6, 20.62, 0.37]
  - [76, 10, 1.9164140180404778, 3.1263063623988803, 0, 7600, 13, 6, 20.5, 0.28]
  - [77, 10, 1.8498695364119646, 2.843323513590188, 0, 7700, 13, 6, 20.29, 0.19]
  - [78, 10, 2.040930135043193, 2.6866298386615837, 0, 7800, 10, 6, 20, 0.16]
  - [79, 10, 2.061375928018279, 3.0108929208301234, 0, 7900, 12, 6, 20.38, 0.22]
  - [80, 10, 1.9021396283020904, 3.013459369077959, 0, 8000, 13, 6, 20.58, 0.35]
  - [81, 10, 2.4017750235837485, 3.1097855613575214, 0, 8100, 10, 6, 20.54, 0.31]
  - [82, 10, 1.5154753508796197, 2.673128689342817, 0, 8200, 10, 6, 19.99, 0.1]
  - [83, 10, 1.939756754307559, 2.7581879533209412, 0, 8300, 12, 6, 20.01, 0.11]
  - [84, 10, 1.6238570341322411, 2.6892616783084966, 0, 8400, 10, 6, 20.64, 0.38]
  - [85, 10, 1.7534238672092577, 2.722342785319401, 0, 8500, 9, 6, 20.23, 0.2]
  - [86, 10, 2.2868416994791563, 2.904036868049799, 0, 8600, 13, 6, 20.31, 0.27]
  - [87, 10, 2.161551174919726, 2.979533669137774, 0, 8700, 13, 6, 20.2, 0.25]
  - [88, 10, 2.323005348697744, 2.743398570462976, 0, 8800, 11, 6, 20.27, 0.31]
  - [89, 10, 2.05068234459705, 2.718457862148252, 0, 8900, 11, 6, 20.87, 0.52]
  - [90, 10, 2.2953626796502893, 2.9051085956556615, 0, 9000, 12, 6, 20.32, 0.26]
  - [91, 10, 2.672984373221509, 3.050695201542896, 0, 9100, 12, 6, 20.51, 0.36]
  - [92, 10, 2.358450727007682, 2.9252450630735742, 0, 9200, 12, 6, 20.66, 0.42]
  - [93, 10, 2.423834790101774, 3.0220308845883777, 0, 9300, 10, 6, 20.63, 0.36]
  - [94, 10, 1.7800262225033554, 2.8256921264412775, 0, 9400, 9, 6, 20.37, 0.24]
  - [95, 10, 2.248254464392481, 3.077225277379177, 0, 9500, 12, 6, 20.78, 0.44]
  - [96, 10, 2.3636692473350207, 2.9625910028701385, 0, 9600, 11, 6, 20.9, 0.53]
  - [97, 10, 2.19347203788004, 3.060692605980874, 0, 9700, 11, 6, 20.9, 0.55]
  - [98, 10, 2.0474200891229013, 3.024964281703184, 0, 9800, 13, 6, 20.84, 0.5]
  - [99, 10, 2.145382420178586, 2.787812903961062, 0, 9900, 11, 6, 21.28, 0.68]
# checksum 7be4f1466489ff3c
