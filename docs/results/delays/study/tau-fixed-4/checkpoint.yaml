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

rng: 4150151883087606866 1023593301029942947 9932060650586371153 12514550556406868862 216965945012028818 1608746777510509536 10663705312555441101 13062926327078187789 4580473625158751281 13024212161894175903 15367835639672455731 12180910728082628130 697807177262923045 13312387492104127254 4261183716057528761 10184556906300305082 12691515029479067540 4290524417332302829 17399395231690531996 5036299941052491960 5409397256413130497 9798705095920179834 12423298861490528228 9373896495520598942 17566076717632145787 16532656315549864011 4475988384236030922 13984463394808749001 667638741623982469 12385928336661947969 12167897029847287444 12218041915680639752 6395898766233560459 13206210335281306936 10215997407175420293 12860433405662189146 13579180424391094014 13311498620682950358 15036147459242056291 5617143541418425435 1140067289614626997 11543043110820232063 1082952296914864433 495024215662898013 3438433695168556507 13802486129388590245 10156569427505141448 13613111612872373377 8227150208953287147 4441577204535710617 588487472268901142 6102342885372543490 17681944496076610394 10470714770384066039 10656434034108313726 5991579580890303377 17092347674893884176 16169688587629295829 12183362195429057034 17973830851216507859 18067645670003107175 17788961618395826728 13073588931252709614 7561727622738461538 756114969949802920 8127939704697120165 2574459584102978775 14923355666408266475 17356062436610713304 8345927878228162687 9193573981650260768 861769538667371570 7313990458525547534 2346014414382470323 16272618164196759460 2634319657551057917 3974454492626364343 17006074045922074264 2773655201875829104 17793081273512948127 3608092574497507403 1774003292519109133 3028938989424200363 7059055886527876554 10383962721050102952 2327295317784298067 2290522304298542530 8153741953539762628 10622826804626857034 4314524674510461478 17842026196031106930 10562727010982520228 15128823443956061793 12770656933316650724 16366183477992139356 13683329767668979008 8376933362323255110 6908825104773037398 17598606844833138351 4824171074943532903 18391469029491748104 10833032854065884042 11794775203217188945 8812190071557758457 16372608414594950925 2340279860187317087 10389492137471200317 12594101349017473349 16046121584514455225 17767244284083985500 16591016320223406837 15754721617700030601 4245882061964498601 9892188625452767789 8979528263311047783 4240594078579963383 11965425002811723760 13287521897743817812 1052015314160141637 8190756981514756852 16847044103543395539 1982353964781682016 11980270260057506339 2823230219022981552 3463622408135360080 12409624338894706847 1993667879763316041 13185121906647325888 7958645887092347112 7506274986795056211 6714917805722020729 16543495817505297870 13304201042367549381 5885456806590786144 3572169660101878582 10410374066336719213 2147162721017823839 4696346962890779933 1056802503689224146 18230043564964900184 10189473941821678915 2241918038484120672 8502000050021252710 1623233057217080896 2835425649316439197 2637699432208710899 8069613718801306978 8659128669993833025 15766232569644131325 11904422299929449096 8264069740418345495 4910896866103513422 10522626154807166595 2173171265532676252 13184668311311788894 16110219267218557943 9241464332225632773 6103902773928137252 1889861974911633391 9105571672955593980 17461316088124464868 2161339910169112584 17569279955436237543 232461506648183122 1408649643070582077 7117046618797901098 11657058896372943673 9094662618921514877 6448527239412997896 5892743259245243161 1786007627262097086 14184032580293365165 13751622932789034480 15471327155409432646 14339234751019535710 1964421280180942796 6670677165498560681 2843842009793201917 13051207382337291513 1551595430275490931 12443280618480800493 12938783622480026393 16744446054721161755 1128023848683543304 11131535086697563475 4427619896713259955 6690607320884946755 13567140583271885802 12900198307827086749 9571102332785073672 9530223274627967527 10888912722283719186 12063135073184183243 5089482183786634279 9892429708472056799 13413997805204204434 14583829013195913381 8506773866796832604 12093597158584194008 16256377203084290272 1633056115445730747 15747576694067817955 12313395673441924819 7786130316277779635 1075130377562269115 6335346871097552077 15753665115728624501 734914479798101401 1008234553072678152 839366368313425447 13395789377758583486 18205829944858941943 1479309492371678983 16676809400292916910 12142195094544458804 7212838653233441029 10090227204700864476 13535225558086985391 4052112097169269581 3641650357955674035 17884401378835468111 9754209248068572598 13863602173384945536 10605332185268457567 12778175648380315890 7236724454348710770 13999761100537985847 11812179073850343926 5826061610280590183 12417781831916738270 8873920781643964626 6724032646970662407 16104978561348727397 9930193998749619082 9019233561876431235 281892111898865784 2289510182948582730 10305438684923316976 14914327277095831188 16036568681160910257 13448651820569838156 8614270667273006258 6569221692205022007 17515214255362464524 8143567677417825094 5119064512552940836 3232915218820069090 3074925256879960292 391238247901392192 8486449919793529774 17065000004675354416 15744386297657602969 18065509811162866903 9655963894186079624 17816969219855402121 1711290266462918151 11347435730048553235 7468170405758701000 8074839667183981772 13767346187870273667 14710184109211371647 17604337655769770648 17106240356740177486 3433513622026718073 11220394253891969600 1555634532831172703 13318220816756702751 18292912541902736856 15360853567149502775 14723800974863461272 14238146929872281399 18123858577078327980 6462125795622462418 14557049554859869634 13976175652058911610 16814511790456208420 13531045157224544358 14256018677668780759 994971667096591989 18120763001359545986 8258264947900447921 14962048401535975526 3604322130436654182 16026168371075918600 6123909847190655007 6748069362798520642 11491043318971314456 12803840340168487376 1909513257433645765 10928657097031262351 12784700985731789330 7186220565842469478 17399042925216385432 14038392078118570393 3043321177012859106 14629160386658602497 5830087711115229450 13523657341955713938 18273870574251279893 1904716264668641826 8239754839970821726 6252874756370923827 12697360284100397089 7843918574283657415 2753367846307420702 12473892855675323902 8882865841289921297 2285744556108078965 11202082330589834836 4750095316718997805 4976853750238187873 13185601220965446110 70
next_genome_id: 10100
next_species_id: 204
threshold: 6
innovations:
  next_node: 13
  next_innovation: 28
  connections: [[0, 5, 0], [0, 6, 5], [0, 7, 10], [0, 8, 15], [0, 12, 26], [1, 5, 1], [1, 6, 6], [1, 7, 11], [1, 8, 16], [1, 10, 22], [2, 5, 2], [2, 6, 7], [2, 7, 12], [2, 8, 17], [3, 5, 3], [3, 6, 8], [3, 7, 13], [3, 8, 18], [3, 11, 24], [4, 5, 4], [4, 6, 9], [4, 7, 14], [4, 8, 19], [4, 9, 20], [9, 6, 21], [10, 6, 23], [11, 7, 25], [12, 7, 27]]
  splits: [[0, 7, 12], [1, 6, 10], [3, 7, 11], [4, 6, 9]]
genomes:
  - id: 10000
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10001
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1093281483632809, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.7627211985390923, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7478211198788136, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9495994576997504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.492213599180803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8842759962940046, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1362612429813916, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27449342770073104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.3607579679828472, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17364547296630792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.6248974808467724, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9933138665119562, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11698416419681323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2741990733920665, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.8453933325546591, enabled: true}
  - id: 10002
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.049472641605857466, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2297189814914327, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.226361083517347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.853897802768889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.0427283969287906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.941128014634377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.7325426153796055, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8337726187958743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.6827235266438476, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3562921481953074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.31726182008276227, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15480509326722589, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10003
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00666089704963696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.226361083517347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.120565026388503, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.853897802768889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0814636089398935, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.941128014634377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34915028000436593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8337726187958743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8322588733726384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2040537218970455, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22187325925805546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15780339095080012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10004
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.552588580279114, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27449342770073104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.684131941481783, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.1704814654586995, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24854089382682165, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.14214732102685496, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.06883075419507342, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.09324309861722674, enabled: true}
  - id: 10005
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.2963039245960031, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.913594149988738, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.492213599180803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.153546774918369, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3292712356283203, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27449342770073104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.8555484311620271, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.7477951812858596, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.304874586724333, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2408366842082377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10006
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.2676403359194914, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.638459113027271, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4350012664381247, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.39755302838266793, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3612642544131638, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1404130500131138, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.04801878057759308, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.8430725569060561, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.1684476131879693, enabled: true}
  - id: 10007
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5667439794588369, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8013067922780914, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.6623349934405829, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.2009654183218976, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9223674001284081, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4517787511460894, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0859376467745943, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.2613034869028037, enabled: true}
  - id: 10008
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.6332578834759167, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.992432848308201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7098122807826104, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3050207645510916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.492213599180803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.2514421296227967, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27449342770073104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.628247442679303, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.08709155072440092, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9670869937502606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11698416419681323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9340079524884264, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.18285533343949367, enabled: true}
  - id: 10009
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: gaussian}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.6404758540289457, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00666089704963696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3050207645510916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.38824990280236477, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.492213599180803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0134048178507427, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.24328271493595888, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.608148621769776, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34915028000436593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.976387920157695, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11698416419681323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3562921481953074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2408366842082377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10010
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.374470066905002, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.0541601775581393, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.666155587217177, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.0818664061806621, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10011
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.689973259097723, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.226361083517347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.739267172873628, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5481286858872699, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.7325448860163439, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.0157057878025747, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8337726187958743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3562921481953074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.6346009966218915, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5464087297100091, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10012
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.07550000652786071, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.992432848308201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9908674505693593, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.070740209488479, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5004595331087978, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.6198929327013372, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.437756961973397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34915028000436593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.111261428350809, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8322588733726384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.4055786658142053, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22187325925805546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.41281131917536706, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.9320956688845269, enabled: true}
  - id: 10013
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00666089704963696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.538111560777459, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5451765799972094, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9940848154234097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34915028000436593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8337726187958743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22187325925805546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.009221557861244123, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0419471599828087, enabled: true}
  - id: 10014
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.992432848308201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.3050207645510916, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.492213599180803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27449342770073104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.437756961973397, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17364547296630792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0847051264202605, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11698416419681323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6742462365542344, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9158850757115076, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3552382974008486, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10015
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.3061728858525272, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.06572837476055504, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.878266638947847, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.2274725185735045, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.18831268115954847, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1352550380983994, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7781916225452639, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.15075613454129821, enabled: true}
  - id: 10016
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.2020052167992414, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00666089704963696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.5404435919313273, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.226361083517347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.062612393505168, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.853897802768889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.941128014634377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34915028000436593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.49324779038224076, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.8322588733726384, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3562921481953074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.2330498793261072, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15780339095080012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.23024793288960066, enabled: true}
  - id: 10017
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.992432848308201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.7145613602876377, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.492213599180803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5947716480484453, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.501360124246138, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.050161938439708786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.27449342770073104, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.655691721155207, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.17364547296630792, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9670869937502606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11698416419681323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.9925874649007798, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3062230699682989, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10018
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.3114258238192869, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -1.3491136789066696, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.3174629520982672, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7190471455206608, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8756992414118794, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.6396244060374743, enabled: true}
  - id: 10019
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: identity}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: sine}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.90261320606887, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.00666089704963696, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 3.226361083517347, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -2.987594140668099, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.853897802768889, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.941128014634377, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.34915028000436593, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8337726187958743, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.1131647197283463, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.3562921481953074, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.22187325925805546, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.15780339095080012, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10020
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: identity}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.992432848308201, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18220576011779926, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.05352504690665816, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.492213599180803, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.7213425442875034, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.08394699692862514, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.243661712567326, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.015686193603205945, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.8743157043223064, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.31050413695727064, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.9670869937502606, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4625890900728844, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.11698416419681323, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.8155018930394525, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.2408366842082377, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7929202455551755, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 10021
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5154678838285527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.227782490471423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.080178699230636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06000733639422118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6919756714119147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4074130319616725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6154487053984742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4070543507294506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.530575917416556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4471979784058109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.214027359825811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 10022
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: cosine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9818415709962299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.900336043788613, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -1.3391510442985601, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.9206270583353926, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.14185374834671752, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.14430496153301792, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.03257047249425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.765560490735335, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.925380968186479, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.024519214489279628, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5758238126082812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.40370380394028393, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.2571624281905778, enabled: true}
  - id: 10023
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.1670610086130346, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.227782490471423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.2155143239833721, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5933598640186366, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.310329707800353, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.2630370633107784, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15856319106656797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44862254219145137, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4070543507294506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.530575917416556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4471979784058109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6395297620303197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 10024
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5154678838285527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.227782490471423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.09488191051937062, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5592135069657639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22335604942877815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6919756714119147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.10746432923650631, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15856319106656797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9000664107320224, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.011083397922075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.547035798971363, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.519605616362474, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 10025
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: gaussian}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5154678838285527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.080178699230636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7005306005798326, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.06000733639422118, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36362019677281066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4074130319616725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5349204111066415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4070543507294506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.142649373746075, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4471979784058109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.853153249674679, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21378980680257198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.214027359825811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 10026
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.1917432907174272, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.227782490471423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.882741496169415, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08198049345185589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22335604942877815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6919756714119147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.4074130319616725, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15856319106656797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9459267339885198, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.530575917416556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.214027359825811, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 10027
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.525580391868348, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8073215131275311, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4652818816578206, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7321080617107968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.4148608677193053, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.5910900597964637, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36362019677281066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.03257047249425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5349204111066415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7217437543614673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6031495879055554, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4973053522027612, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.6753807104559666, enabled: true}
  - id: 10028
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.197706794735171, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.227782490471423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.13176993766029, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.006249867748804622, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5592135069657639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22335604942877815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.15196757847180342, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.419360963266858, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15856319106656797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.530575917416556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5887817854953206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6395297620303197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7783980061092215, enabled: true}
  - id: 10029
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5154678838285527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0066679471305475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.9699231805988882, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855137026492163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5592135069657639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22335604942877815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.7592425330910019, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02201296785132345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5349204111066415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.1063152974669048, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6395297620303197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 10030
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 3.3207647369411744, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9818415709962299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08198049345185589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855137026492163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5592135069657639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5576175741315789, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.03257047249425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15856319106656797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7217437543614673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.2927299815250068, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5887817854953206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6395297620303197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.3385741082681701, enabled: true}
  - id: 10031
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.584106655755169, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 0.09864482788925555, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 2.080178699230636, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08198049345185589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.7704353679921077, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.41041705546067553, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.22335604942877815, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4454265724056914, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02201296785132345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.6154487053984742, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4070543507294506, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.599219964270212, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4471979784058109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.8136308433029007, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2424017198135449, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 10032
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.2860827019728998, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.9818415709962299, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.0066679471305475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.7321080617107968, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855137026492163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36362019677281066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 1.03257047249425, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5349204111066415, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 1.9223032686684327, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.09401347104831884, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.505947832343884, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7217437543614673, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.49638300818450637, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.7332364449042923, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2853443811395642, enabled: true}
  - id: 10033
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08198049345185589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5592135069657639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36362019677281066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02201296785132345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15856319106656797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2052622033230764, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -3.818874429718883, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5758238126082812, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5887817854953206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6395297620303197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.30848198188808273, enabled: true}
  - id: 10034
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5154678838285527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08198049345185589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.5855137026492163, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.36362019677281066, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02201296785132345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.0940584342381785, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.298493842325217, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -4.564732171271526, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8525996319268814, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.21378980680257198, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 10035
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5154678838285527, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.227782490471423, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.5256034433584345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08198049345185589, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.4393380765474417, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.5592135069657639, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.19770151250684173, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.9207962728892665, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: 0.02201296785132345, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.15856319106656797, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.24989921519586156, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.530575917416556, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.5887817854953206, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.595314914154226, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.39304999806669, enabled: true}
  - id: 10036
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10037
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.947984266506494, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.8808807304490349, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.041340017861469625, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0325705559852087, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.364764676969477, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 2.488101626829197, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10038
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.7927387822355108, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.8959758335441723, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9151089151208185, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.6820373404089963, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.0549072073424561, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7422124304610549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.456307926334972, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.046241701230860244, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2501057508604894, enabled: true}
  - id: 10039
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6580462493413861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.1586422641983856, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.3922737678563566, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.3366168613962737, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.828291370149188, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2126574308035778, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.667456171695173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -1.136816616843763, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10040
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.295687112630356, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.35396786767711647, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.13323720461401728, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6580462493413861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.2741026070692313, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.002164864211291, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.9854144076380553, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7335272712239942, enabled: true}
  - id: 10041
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.041541829235221955, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6580462493413861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5312554335920975, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 2.456244003961293, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10042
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9377612993090194, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.2575502901557228, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.15475451036796173, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3130954127313812, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8183885742416375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.818550967282686, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.9076150467217468, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.2676787710861597, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.057568551017714, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6847843479092561, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0774875585967592, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2501057508604894, enabled: true}
  - id: 10043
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8530866985049473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.394687260101569, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.3639554416520925, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8183885742416375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.7360243793145083, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7422124304610549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.667456171695173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.0316050198963946, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9295902188802552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.19093060784555102, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2501057508604894, enabled: true}
  - id: 10044
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.627371381887823, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.038113421690366, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.901078517820284, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.491467764663486, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3121563931008606, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.13844848133496496, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10045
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.18062779305509347, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.7108648702561402, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.4646765647390095, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.664206867964286, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7422124304610549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.667456171695173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.4749574202046805, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10046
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.1774961428531614, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.9554698121013318, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3123992958909078, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -3.0174794824363578, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.11360184344741131, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.7806704772559456, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.7724301736573258, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10047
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.48970206269318217, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.92487276051095, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.4671830275660432, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9563370166054033, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.35382570091431986, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.667456171695173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9186020299544813, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.34765458039995856, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10048
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: cosine}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.753702139460819, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.3233164685952685, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6580462493413861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.34526452458616663, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8183885742416375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8272980990089844, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7422124304610549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.667456171695173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6802436870484367, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8547025720288798, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.9355326890026023, enabled: true}
  - id: 10049
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.868015310333422, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.6507243165634933, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.330936795841138, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8183885742416375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7422124304610549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.4463306439229147, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9295902188802552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2501057508604894, enabled: true}
  - id: 10050
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.1583782682671756, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 1.0700461500944118, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.976371388966796, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.382823587208412, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1607945577696288, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.2548373864248346, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.5773373665193747, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10051
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.15795435897101712, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.340947894209579, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.3963512984950725, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7524797502005748, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.7800936689435873, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.79091105406602, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.595594072826494, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.0902878883910678, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10052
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5318324595056882, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.12475287569371035, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.667456171695173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9295902188802552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8365824934686875, enabled: true}
  - id: 10053
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: gaussian}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5926273135226054, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.1161406940131195, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.41998599799763725, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17392037610608335, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.058463431095265084, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: -0.011142825829025371, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.35625115411489583, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10054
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
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5857400079349957, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.6580462493413861, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8183885742416375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.667456171695173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -1.0080539050023987, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2565355265218103, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4836779338655233, enabled: true}
  - id: 10055
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 4.862331757888677, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.4906545155906057, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.5567141397650377, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.4079560510299085, enabled: true}
  - id: 10056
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.7420341878859231, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.982022976488861, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.093925943646651, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.9522202831964148, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.8949114639521984, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.3965405301264089, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.14935026701655116, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.29514108704158726, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.2175288071044932, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.26554860360900334, enabled: true}
  - id: 10057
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.544779668415267, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.034406147187600045, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.8037545311357879, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.6635101211031103, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8183885742416375, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7422124304610549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.689358252966892, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.4668966879638115, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9295902188802552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0951890610042043, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2501057508604894, enabled: true}
  - id: 10058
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
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.892955661578808, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.237004544027822, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.2123063231763871, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.23702448847267582, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -2.0547595588504204, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3045158475559693, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.35619105402990714, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8824326449829005, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.756576988141809, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.3338857148748299, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.082968316708251, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9344587172073043, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.6137889494355178, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.3887908865918057, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.1662578039833637, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.6086131060994069, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.0935310800766578, enabled: true}
  - id: 10059
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: -0.6349940320823022, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10377426588925354, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 5.188409578031293, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.08520721234846962, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7052896425082349, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7013545006752986, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7607872505172324, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.1676847131712906, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -3.0225929360312587, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.1209065356356316, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.18884779878009716, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 4.667456171695173, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1053668582504819, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5183442951876753, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.9295902188802552, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.24339041329520197, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.47439041126515635, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.2501057508604894, enabled: true}
  - id: 10060
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567603799327025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6018045220973258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9256030029795291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.17067893552640845, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7666018327942695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5183218641880118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9807120769488695, enabled: true}
  - id: 10061
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0941291449029429, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.301010801771914, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.235168977478303, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6273709031127668, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15841028185287892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4552751309681087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6456181093042341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3453311185805228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.073948656430746, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.2294801907826907, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7739944080764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.5292732105161133, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.887468814986933, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.24875973334406, enabled: true}
  - id: 10062
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4691179617419996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0866544244477372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9256030029795291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5057267604551399, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.20659899204684068, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.3874824935074965, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.877859121326568, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5661804100241401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03354647867718974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7666018327942695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.1310123001775876, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5036887087955177, enabled: true}
  - id: 10063
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.481929447362464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.13930083921219, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15841028185287892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4552751309681087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6456181093042341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3453311185805228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.7656288094321244, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0236522857316124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7739944080764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.16934264599641935, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.24875973334406, enabled: true}
  - id: 10064
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: sine}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.481929447362464, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567603799327025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15841028185287892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4552751309681087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6456181093042341, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3453311185805228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -1.8538215084730505, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0236522857316124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7739944080764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 1.4328694176386405, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5610339998369815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6229675487211418, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.24875973334406, enabled: true}
  - id: 10065
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1766583351109314, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.51871689197074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4691179617419996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.1895722991718691, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0866544244477372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9610746254620726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3245681403901917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4392065792791513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.213256940562812, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.817560006544901, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.412449045192884, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5661804100241401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.233205122429793, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5196183419532671, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03354647867718974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3258657790219254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4400189030446918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5036887087955177, enabled: true}
  - id: 10066
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5687839294828423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.943587693219107, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6018045220973258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7289038617481325, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4392065792791513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5661804100241401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8274203286625689, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03354647867718974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3258657790219254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.03571008716437851, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5183218641880118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5036887087955177, enabled: true}
  - id: 10067
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.335379521647156, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.245033394478452, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.1908618290407316, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.5612571387358007, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0866544244477372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9610746254620726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4392065792791513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2570309632925603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.4759969065818576, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.5755839025629623, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.6224525037764891, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4400189030446918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5183218641880118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9807120769488695, enabled: true}
  - id: 10068
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: cosine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567603799327025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6018045220973258, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9256030029795291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.21519835028411105, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.14871493757515786, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5688065276812599, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5772271971114218, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5183218641880118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.9807120769488695, enabled: true}
  - id: 10069
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: -0.4189528583365063, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.51871689197074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.8489757984376467, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.4691179617419996, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 1.3071139028054493, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7262867534984863, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4203669423763692, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3245681403901917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4392065792791513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2570309632925603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.4545256290208175, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.8860250211190372, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.2660511748853289, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.5272187368869169, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3258657790219254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4400189030446918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5036887087955177, enabled: true}
  - id: 10070
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: gaussian}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: identity}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5687839294828423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.354653305862042, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10838944381742266, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.7567603799327025, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4552751309681087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7285493021215086, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.9716635254776946, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2570309632925603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5661804100241401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0236522857316124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7739944080764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3258657790219254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.4400189030446918, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.24875973334406, enabled: true}
  - id: 10071
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.663668025472166, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.14610998819951407, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3355493961381697, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.2696414643806868, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9256030029795291, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3453311185805228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5151421069843949, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.4358874609133223, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7739944080764, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.7666018327942695, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.3498406199613442, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.5183218641880118, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.24875973334406, enabled: true}
  - id: 10072
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: identity}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.714653868948895, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.418855743006345, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.40130044916854, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.15841028185287892, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.7209299495572865, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9011810550253863, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3245681403901917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.3453311185805228, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.285363198211952, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.5661804100241401, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.7294534543332345, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.8050852133165176, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03354647867718974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5610339998369815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.8589621247560812, enabled: true}
  - id: 10073
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5687839294828423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.51871689197074, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.510812183797109, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.0866544244477372, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9610746254620726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3245681403901917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4392065792791513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.2570309632925603, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 1.076359741606578, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.217723354075309, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03354647867718974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.3258657790219254, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.3274870771791225, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.7810407601865003, enabled: true}
  - id: 10074
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sigmoid}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.5687839294828423, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 4.126410811395559, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: -0.6885744680255026, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.27599146451941836, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.4552751309681087, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.9610746254620726, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 2.3245681403901917, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.4392065792791513, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.458318281208879, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.0236522857316124, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.1304801879672017, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.03354647867718974, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.5610339998369815, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.7602651645696334, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.24875973334406, enabled: true}
  - id: 10075
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: sine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3136907422680818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.878012949768898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3410209323828433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8948931668743902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.432418781444025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.075541135885479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.109547821121299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10076
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7870761098110876, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.39967765030505586, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.530126634040999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.406677533906999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2983932394472233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0608775396282168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10077
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1216732969476786, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.05060408558768109, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.717213225873877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.292113351794841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3715032355302782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4075153624228594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10078
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9971189272268457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.0020140079773245, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5081308357317176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.173192429120156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -1.0613412036530971, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6666879781806794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.406677533906999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.5661177151687142, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.07687942519012936, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.65725926857571, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.453778091244569, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0608775396282168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10079
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.017924735268027625, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.2452915591424116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.17694602100820134, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3410209323828433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.3398638112898036, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.075541135885479, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.925357547640873, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3170218732998998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10080
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.5138217850253564, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.7656822504693619, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.797258444806868, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.41493012384361083, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.878012949768898, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.5173541088668041, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.3410209323828433, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.8948931668743902, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.0798274552442693, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.8158092713783713, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.432418781444025, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8415685185461022, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.6032459193472681, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10081
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.37765629090347375, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10741330794519338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.556371189426343, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.014733783332716355, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.9383670084728463, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.08387040111237248, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10082
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9971189272268457, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.21922169383816803, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.3424301386829924, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.173192429120156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.6828084986738774, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -0.5988662180895694, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -3.334789827923391, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6666879781806794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.406677533906999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.24423793318728504, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4103512446032526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2983932394472233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.20775230017992, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0608775396282168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10083
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.3136907422680818, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5642679288976984, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8242817473881079, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.8115966050250805, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.21266467906875164, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.02765691920503116, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.530126634040999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.412189827305777, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.1997647902586026, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: 0.16431398103553096, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.2277832968397974, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.109547821121299, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10084
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.10741330794519338, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.526103702883592, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.224155499732116, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.9960619612250131, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.17077891539781703, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.4804606580277696, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.32893060877224056, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.15736016951600756, enabled: true}
  - id: 10085
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.6293753364806252, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.28397236402913684, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.96623851940105, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.717213225873877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.5845996270878429, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.292113351794841, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3715032355302782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4075153624228594, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10086
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9351663722240864, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.445179327630566, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.997128776460945, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.628189808767652, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.530126634040999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.353465914834895, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.533831457836383, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.4558871931159991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.285819760866101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10087
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: sine}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.0624459815333937, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.8933574985582338, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.717213225873877, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1999439232996767, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.8600712748309214, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.3715032355302782, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10088
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: cosine}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.4219624925773473, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.476546706741565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: -0.06665424438550627, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 4.753790948892645, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.563697519513828, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.1589199060704524, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.1558348437410295, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.43961898020442, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.056335882463210196, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.2897539126866757, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.0571591167882225, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10089
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: gaussian}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: gaussian}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.476546706741565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 0.6750652628073182, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.7240299567730946, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.057384992731755, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.5488847001832713, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.8822332441490994, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 3.382897633545464, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 1.2736611727090261, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.09758284814360385, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10090
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 2.9740188824986267, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5081308357317176, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.137638393999135, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.530126634040999, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.44219877070940267, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 2.459813379756958, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.4356306815089423, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.7691993537257991, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.285819760866101, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 0.3170218732998998, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10091
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: identity}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9317494773412679, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.476546706741565, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.6174925456479468, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 5.173192429120156, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.23713660660518948, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -2.459946246009735, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -1.6666879781806794, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.09145920064893626, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 3.406677533906999, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.3449305086931127, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.4103512446032526, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.2983932394472233, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 1.4026335521918525, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: 1.0608775396282168, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 10092
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 2.5000326002240874, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07482594155666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.5033227480686577, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7984670119688999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.25494179284457796, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17984568095145753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.1498381092094023, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5325766568694208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.4088786501251795, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8564600669961483, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6060606178087629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2537476881992584, enabled: true}
  - id: 10093
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5234950070880497, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07482594155666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -1.320794604651931, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.781713996975935, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7984670119688999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37086408547923294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17984568095145753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5325766568694208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7791229081101556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.28107723207783913, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.17601943620165758, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -2.196854064309191, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2537476881992584, enabled: true}
  - id: 10094
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: cosine}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.2193097657177139, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: 0.26458601715175667, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6056335755799367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -1.1387882514378973, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7984670119688999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37086408547923294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.20697070491778344, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5325766568694208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2863506409889798, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.781244601795316, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6060606178087629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.3131460930294587, enabled: true}
  - id: 10095
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sine}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07482594155666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6056335755799367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 0.9838368340533237, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7984670119688999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37086408547923294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17984568095145753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.149138016736565, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5325766568694208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.12216156816574308, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.8272671647017386, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6060606178087629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 0.14931167927500888, enabled: true}
  - id: 10096
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.9375455072338507, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.3713470762171778, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.2592036550132765, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: -0.7243358297266493, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.0784494603603898, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.8321067034619551, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17984568095145753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.771113951930159, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5325766568694208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.2608005440061625, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8181132131892964, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6060606178087629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2537476881992584, enabled: true}
  - id: 10097
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.539253201850759, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.040040312505754, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07482594155666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6271131149347973, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7555616912039224, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24652039512271812, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17984568095145753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.4398515040681097, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5325766568694208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -2.836132587894485, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6060606178087629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.2537476881992584, enabled: true}
  - id: 10098
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: cosine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: identity}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07482594155666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.10865657910135573, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 1.7569587963619147, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37086408547923294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: 0.389944487993479, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5325766568694208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7791229081101556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.7808326688465452, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: -0.14732121094792294, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.5730274027368345, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -1.0865491139858676, enabled: true}
  - id: 10099
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: gaussian}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: cosine}
      - {id: 3, kind: input, activation: sine}
      - {id: 4, kind: input, activation: sine}
      - {id: 5, kind: output, activation: identity}
      - {id: 6, kind: output, activation: gaussian}
      - {id: 7, kind: output, activation: sigmoid}
      - {id: 8, kind: output, activation: cosine}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 1.3374296185476027, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 3.5385260072346707, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.07482594155666, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: -0.6056335755799367, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: 0.7984670119688999, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.37086408547923294, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.17984568095145753, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: -0.5371219724196572, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5325766568694208, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -1.7791229081101556, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: 0.1661962103487109, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -1.6060606178087629, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: -0.7490118536190384, enabled: true}
species:
  - id: 63
    best_fitness: 10
    last_improved: 39
    created: 38
    members: [10000, 10001, 10002, 10003, 10004, 10005, 10006, 10007, 10008, 10009, 10010, 10011, 10012, 10013, 10014, 10015, 10016, 10017, 10018, 10019, 10020]
    representative:
      id: 9908
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: identity}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: cosine}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.9122885706527785, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.012649565701321, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.456582813005749, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 2.1251211936256476, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.2551241020463261, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 3.5706700045178033, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.4941388288247293, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -3.161522094580815, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.1553173105741389, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -1.5931233004235583, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5720136304466797, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 0.84881170898556, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: -0.9127558939447807, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.6618901450079, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.1086815174966147, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.11698416419681323, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.8362447502447776, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.5007115287172252, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.26647899158997934, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.46522523289008233, enabled: true}
  - id: 164
    best_fitness: 10
    last_improved: 87
    created: 87
    members: [10022, 10025, 10027, 10028, 10029, 10030, 10032, 10033, 10034]
    representative:
      id: 9951
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.1368375709875134, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.9818415709962299, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.0066679471305475, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: -0.7321080617107968, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.5855137026492163, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -2.529461033870702, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.13063630445278204, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.36362019677281066, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 1.03257047249425, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -0.5349204111066415, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.5404951605806754, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.16948477727094946, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -3.6886214284697645, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.7217437543614673, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.5758238126082812, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.21378980680257198, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.6441528620508838, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.6665629058654645, enabled: true}
  - id: 182
    best_fitness: 10
    last_improved: 94
    created: 94
    members: [10036, 10037, 10038, 10039, 10040, 10041, 10042, 10043, 10044, 10045, 10046, 10047, 10048, 10049, 10050, 10051, 10052, 10053, 10054, 10055, 10056, 10057, 10058, 10059]
    representative:
      id: 9923
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: sigmoid}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.054846765494917, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.611724304254326, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.6418245569585492, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 5.74637228708019, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.433605258366275, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.6443866294202245, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -1.4318348334196305, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 1.3714269560980095, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.548959623395869, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.4284332148264618, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.9460939586185977, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.6097490533391854, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.851553406648238, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.432418781444025, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.675035427832695, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: -0.07476729823683581, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.7572197416522577, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.3109485648553747, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.4018209644476802, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.6129217368676427, enabled: true}
  - id: 183
    best_fitness: 10
    last_improved: 96
    created: 94
    members: [10060, 10061, 10062, 10065, 10066, 10067, 10068, 10070, 10071, 10072, 10073]
    representative:
      id: 9949
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: sine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: gaussian}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.2976028608560493, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.721112974758486, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.6321719150846281, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 4.074853012732612, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 1.4570403308081343, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7668656562961546, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: 0.888258790071662, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.01871285625023919, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -3.086670387498409, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.7381288867245988, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.356719003444497, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.09302168238093422, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.4406083951789643, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.237876420546031, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.29946563425578454, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 2.0574741034776327, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.017060725444177888, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.0404063025377821, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.8642972678770446, enabled: true}
  - id: 198
    best_fitness: 10
    last_improved: 99
    created: 98
    members: [10075, 10076, 10077, 10078, 10079, 10080, 10081, 10082, 10083, 10084, 10085, 10086, 10087, 10088, 10089, 10090, 10091]
    representative:
      id: 9993
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: identity}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: cosine}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 1.0848686950098554, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.269147780351545, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 0.20433722809672905, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.6591940373732976, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.8803337641978728, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 5.232330483017588, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.7941974012713051, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: -0.6333433997964735, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.07956801368899954, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.698372906157765, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -2.1103730308366027, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 4.330810263001765, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.37033223280125355, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 1.8349293137971419, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -0.6870230518018894, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.239704715142801, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.4654992346585818, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.319468279345002, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 0.17023012834987372, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 0.5420952138002604, enabled: true}
  - id: 200
    best_fitness: 6.79830458817566
    last_improved: 99
    created: 99
    members: [10021, 10023, 10024, 10026, 10035, 10092, 10093, 10094, 10095, 10096, 10097, 10098, 10099]
    representative:
      id: 9914
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: gaussian}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sine}
        - {id: 7, kind: output, activation: sigmoid}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.4611163457048445, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 3.5157368727147227, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 1.523143826680433, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.06000733639422118, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: 0.011670328093280946, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.21401796086062116, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.04298755855442671, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: 0.5106029078578515, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -0.37086408547923294, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.5743756770234034, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.7347291528772549, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 2.9318185435833097, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -2.245978674906784, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.04921745488975965, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 0.10812031779857556, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.5860231044646302, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -1.2537476881992584, enabled: true}
  - id: 202
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10031]
    representative:
      id: 10031
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sigmoid}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sine}
        - {id: 4, kind: input, activation: sine}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: gaussian}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: identity}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 2.584106655755169, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 0.09864482788925555, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: 2.080178699230636, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.595864364265475, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.08198049345185589, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -0.7704353679921077, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.41041705546067553, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 0.22335604942877815, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.4454265724056914, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: 0.02201296785132345, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: 0.6154487053984742, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 2.155484384379747, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 0.4070543507294506, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.599219964270212, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.9136047230283801, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.4471979784058109, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: -0.75097542665192, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: 1.8136308433029007, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: 1.2424017198135449, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: -0.7152975617729322, enabled: true}
  - id: 203
    best_fitness: 0
    last_improved: 100
    created: 100
    members: [10063, 10064, 10069, 10074]
    representative:
      id: 10063
      inputs: 5
      outputs: 4
      nodes:
        - {id: 0, kind: input, activation: gaussian}
        - {id: 1, kind: input, activation: sine}
        - {id: 2, kind: input, activation: cosine}
        - {id: 3, kind: input, activation: sigmoid}
        - {id: 4, kind: input, activation: sigmoid}
        - {id: 5, kind: output, activation: identity}
        - {id: 6, kind: output, activation: sigmoid}
        - {id: 7, kind: output, activation: identity}
        - {id: 8, kind: output, activation: sigmoid}
      connections:
        - {innovation: 0, source: 0, target: 5, weight: 0.8565411152298827, enabled: true}
        - {innovation: 1, source: 1, target: 5, weight: 4.481929447362464, enabled: true}
        - {innovation: 2, source: 2, target: 5, weight: -0.14266131076100966, enabled: true}
        - {innovation: 3, source: 3, target: 5, weight: 3.13930083921219, enabled: true}
        - {innovation: 4, source: 4, target: 5, weight: 0.15841028185287892, enabled: true}
        - {innovation: 5, source: 0, target: 6, weight: -1.4552751309681087, enabled: true}
        - {innovation: 6, source: 1, target: 6, weight: -0.6456181093042341, enabled: true}
        - {innovation: 7, source: 2, target: 6, weight: 2.357450192735519, enabled: true}
        - {innovation: 8, source: 3, target: 6, weight: -0.3453311185805228, enabled: true}
        - {innovation: 9, source: 4, target: 6, weight: -2.075974216780888, enabled: true}
        - {innovation: 10, source: 0, target: 7, weight: -1.7364821964654542, enabled: true}
        - {innovation: 11, source: 1, target: 7, weight: 3.4207713624241114, enabled: true}
        - {innovation: 12, source: 2, target: 7, weight: 1.7656288094321244, enabled: true}
        - {innovation: 13, source: 3, target: 7, weight: 3.0236522857316124, enabled: true}
        - {innovation: 14, source: 4, target: 7, weight: -1.7739944080764, enabled: true}
        - {innovation: 15, source: 0, target: 8, weight: 0.9682680871237734, enabled: true}
        - {innovation: 16, source: 1, target: 8, weight: 0.16934264599641935, enabled: true}
        - {innovation: 17, source: 2, target: 8, weight: -0.18201600912036203, enabled: true}
        - {innovation: 18, source: 3, target: 8, weight: -1.0699936216027828, enabled: true}
        - {innovation: 19, source: 4, target: 8, weight: 1.24875973334406, enabled: true}
champion:
  fitness: 10
  generation: 11
  genome:
    id: 1131
    inputs: 5
    outputs: 4
    nodes:
      - {id: 0, kind: input, activation: identity}
      - {id: 1, kind: input, activation: sigmoid}
      - {id: 2, kind: input, activation: sigmoid}
      - {id: 3, kind: input, activation: sigmoid}
      - {id: 4, kind: input, activation: sigmoid}
      - {id: 5, kind: output, activation: sigmoid}
      - {id: 6, kind: output, activation: sigmoid}
      - {id: 7, kind: output, activation: identity}
      - {id: 8, kind: output, activation: gaussian}
    connections:
      - {innovation: 0, source: 0, target: 5, weight: 0.8313189481330895, enabled: true}
      - {innovation: 1, source: 1, target: 5, weight: 1.0969143238603782, enabled: true}
      - {innovation: 2, source: 2, target: 5, weight: 0.8501288219863986, enabled: true}
      - {innovation: 3, source: 3, target: 5, weight: 1.9892775558975069, enabled: true}
      - {innovation: 4, source: 4, target: 5, weight: -0.007717788858920216, enabled: true}
      - {innovation: 5, source: 0, target: 6, weight: 0.7802625405764092, enabled: true}
      - {innovation: 6, source: 1, target: 6, weight: 1.0244742276848118, enabled: true}
      - {innovation: 7, source: 2, target: 6, weight: 0.9284217132468133, enabled: true}
      - {innovation: 8, source: 3, target: 6, weight: -1.710256788733538, enabled: true}
      - {innovation: 9, source: 4, target: 6, weight: -0.24001289310351767, enabled: true}
      - {innovation: 10, source: 0, target: 7, weight: -0.5277743649032023, enabled: true}
      - {innovation: 11, source: 1, target: 7, weight: 0.44058743171766074, enabled: true}
      - {innovation: 12, source: 2, target: 7, weight: -0.3797729015292861, enabled: true}
      - {innovation: 13, source: 3, target: 7, weight: 0.5869316972584084, enabled: true}
      - {innovation: 14, source: 4, target: 7, weight: -0.6734154946462261, enabled: true}
      - {innovation: 15, source: 0, target: 8, weight: -0.8505472111058112, enabled: true}
      - {innovation: 16, source: 1, target: 8, weight: 1.5931728736397113, enabled: true}
      - {innovation: 17, source: 2, target: 8, weight: 2.127746578971116, enabled: true}
      - {innovation: 18, source: 3, target: 8, weight: -0.18000825059070164, enabled: true}
      - {innovation: 19, source: 4, target: 8, weight: 1.5986885250271927, enabled: true}
history:
  - [0, 0.996850722406957, 0.010061335194037332, 0.0991793282110583, 0, 68, 4, 6, 20, 0]
  - [1, 1.8294266266746098, 0.04322702659400829, 0.22661483062142143, 0, 190, 6, 6, 20, 0]
  - [2, 1.8294266266746098, 0.0371111718654863, 0.20118783112090322, 0, 200, 7, 6, 20, 0]
  - [3, 4.0558342455350385, 0.11530722404474775, 0.4910573658266737, 0, 345, 5, 6, 20, 0]
  - [4, 4.0558342455350385, 0.1306830205556791, 0.5444263399153102, 0, 400, 2, 6, 20, 0]
  - [5, 4.0558342455350385, 0.18645643192173034, 0.6983358598836676, 0, 500, 1, 6, 20, 0]
  - [6, 4.0558342455350385, 0.15733402962210244, 0.5730618123495654, 0, 600, 1, 6, 20, 0]
  - [7, 6.6680553132926415, 0.2821738966534279, 1.0487317239555516, 0, 777, 3, 6, 20, 0]
  - [8, 6.6680553132926415, 0.34523587153249935, 1.1064858597080438, 0, 800, 5, 6, 20, 0]
  - [9, 6.6680553132926415, 0.24400646225245354, 0.8857376804833382, 0, 900, 6, 6, 20, 0]
  - [10, 9.170720959545596, 0.4045776692745184, 1.342261714607672, 0, 1093, 12, 6, 20, 0]
  - [11, 10, 0.7684935253306533, 1.9543962664204018, 0, 1131, 7, 6, 20, 0]
  - [12, 10, 1.3607587320238226, 2.480550178894415, 0, 1200, 2, 6, 20, 0]
  - [13, 10, 1.2458788458332903, 2.475145461088435, 0, 1300, 3, 6, 20, 0]
  - [14, 10, 0.6141857918686856, 1.7390413645643, 0, 1400, 5, 6, 20, 0]
  - [15, 10, 0.43740683566661254, 1.3694218608068545, 0, 1500, 4, 6, 20, 0]
  - [16, 10, 0.8082634577596411, 1.7908956335744175, 0, 1600, 7, 6, 20, 0]
  - [17, 10, 1.216178707320352, 2.461887249519566, 0, 1718, 10, 6, 20, 0]
  - [18, 10, 1.1647614627297391, 2.354143313388302, 0, 1802, 3, 6, 20, 0]
  - [19, 10, 1.5247102994037471, 2.750097205752456, 0, 1900, 5, 6, 20, 0]
  - [20, 10, 1.3277455884275893, 2.729030484472036, 0, 2000, 5, 6, 20, 0]
  - [21, 10, 1.0670778099463516, 2.362697714269788, 0, 2100, 5, 6, 20, 0]
  - [22, 10, 0.9973403336237264, 2.196107447524666, 0, 2200, 5, 6, 20, 0]
  - [23, 10, 1.0240819092771567, 2.22839386588403, 0, 2300, 6, 6, 20, 0]
  - [24, 10, 0.8209522809528014, 2.1095664906709457, 0, 2400, 5, 6, 20, 0]
  - [25, 10, 0.9017044634904441, 2.266118859136838, 0, 2500, 10, 6, 20.01, 0.01]
  - [26, 10, 1.0930180361066262, 2.4780919017912937, 0, 2600, 10, 6, 20.09, 0.08]
  - [27, 10, 2.1235558543485356, 3.107699815693052, 0, 2700, 8, 6, 20.01, 0.01]
  - [28, 10, 1.1652715920614818, 2.6024053924319985, 0, 2800, 4, 6, 20, 0]
  - [29, 10, 1.7176171587356344, 3.0491517348199633, 0, 2900, 6, 6, 20, 0]
  - [30, 10, 1.7001845952912717, 3.0197999887012354, 0, 3000, 3, 6, 20, 0]
  - [31, 10, 1.493176089236761, 2.9123100658700007, 0, 3100, 4, 6, 20, 0]
  - [32, 10, 1.3596408749635922, 2.818129944684205, 0, 3200, 5, 6, 20.01, 0.01]
  - [33, 10, 1.671630009757757, 2.9251060769842385, 0, 3300, 4, 6, 20, 0]
  - [34, 10, 1.536351412954884, 2.8722820395452255, 0, 3400, 5, 6, 20, 0]
  - [35, 10, 1.9441719222808833, 3.230484469970671, 0, 3500, 6, 6, 20, 0]
  - [36, 10, 1.7488166680017612, 2.988257077758122, 0, 3600, 4, 6, 20, 0]
  - [37, 10, 1.5270900465050343, 2.897626249334543, 0, 3700, 6, 6, 20, 0]
  - [38, 10, 1.2440771954532488, 2.5507671912456797, 0, 3800, 7, 6, 20, 0]
  - [39, 10, 1.0721593630888029, 2.4491034074121134, 0, 3900, 11, 6, 20, 0]
  - [40, 10, 1.9895081460431032, 3.4157861515082204, 0, 4000, 8, 6, 20, 0]
  - [41, 10, 2.222871581239357, 3.5775420827011457, 0, 4110, 5, 6, 20, 0]
  - [42, 10, 1.1818670297073042, 2.5841365728587222, 0, 4223, 7, 6, 20, 0]
  - [43, 10, 1.9040041226472417, 3.200515414286066, 0, 4300, 6, 6, 20, 0]
  - [44, 10, 1.5078971815689248, 2.5550652979687523, 0, 4400, 6, 6, 20, 0]
  - [45, 10, 1.381478986774831, 2.671953225421174, 0, 4500, 6, 6, 20, 0]
  - [46, 10, 1.39408278859333, 2.6991707937659557, 0, 4600, 6, 6, 20, 0]
  - [47, 10, 1.3459493726298684, 2.773876605671973, 0, 4719, 8, 6, 20, 0]
  - [48, 10, 1.5801364948236298, 2.95457289089814, 0, 4800, 8, 6, 20, 0]
  - [49, 10, 1.2885186412895009, 2.6077602850503294, 0, 4900, 8, 6, 20, 0]
  - [50, 10, 1.2766172319100684, 2.7248581137170826, 0, 5024, 10, 6, 20, 0]
  - [51, 10, 1.0835822125019603, 2.4467770595311054, 0, 5126, 9, 6, 20, 0]
  - [52, 10, 2.229893251380213, 3.477117320593376, 0, 5207, 9, 6, 20, 0]
  - [53, 10, 2.0632247546372673, 3.629206298756674, 0, 5308, 8, 6, 20.01, 0.01]
  - [54, 10, 2.1742003714266267, 3.710406245791369, 0, 5408, 9, 6, 19.97, 0]
  - [55, 10, 2.3562092549562537, 3.354261839258078, 0, 5511, 6, 6, 20, 0]
  - [56, 10, 1.5402900975028777, 3.0790775248421, 0, 5611, 8, 6, 20, 0]
  - [57, 10, 2.4866008232661394, 3.537933266001564, 0, 5719, 7, 6, 20, 0]
  - [58, 10, 1.7592613712708391, 2.9438664117308577, 0, 5809, 10, 6, 20, 0]
  - [59, 10, 1.8565828627676382, 3.269527202281795, 0, 5919, 5, 6, 20, 0]
  - [60, 10, 1.8879793217052632, 3.256181698362408, 0, 6000, 4, 6, 20, 0]
  - [61, 10, 2.2482682543810157, 3.360746374431551, 0, 6100, 4, 6, 20, 0]
  - [62, 10, 1.8646951845754653, 3.1744858895460366, 0, 6200, 6, 6, 20, 0]
  - [63, 10, 2.5406171397148825, 3.5272912571510027, 0, 6300, 9, 6, 20, 0]
  - [64, 10, 2.2704523589191945, 3.449489114530458, 0, 6400, 8, 6, 20, 0]
  - [65, 10, 2.6357865908465197, 3.547151938680804, 0, 6500, 14, 6, 20, 0]
  - [66, 10, 2.447033798465907, 3.6446649751012345, 0, 6600, 8, 6, 20, 0]
  - [67, 10, 2.6115459259686666, 3.8474173527040927, 0, 6700, 8, 6, 20, 0]
  - [68, 10, 2.169557012654797, 3.752462411610634, 0, 6800, 8, 6, 20, 0]
  - [69, 10, 2.7631568878731856, 4.114624116868675, 0, 6900, 8, 6, 20, 0]
  - [70, 10, 2.6033878473522547, 3.8885454460155766, 0, 7000, 7, 6, 20, 0]
  - [71, 10, 2.635363919722214, 3.906032768080814, 0, 7100, 10, 6, 20.01, 0.01]
  - [72, 10, 3.035851001741666, 4.054151367520543, 0, 7200, 7, 6, 20, 0.01]
  - [73, 10, 3.1244795736742583, 4.102052923145202, 0, 7300, 9, 6, 20, 0]
  - [74, 10, 2.5259439205144423, 3.996887566546055, 0, 7400, 8, 6, 20, 0]
  - [75, 10, 1.9321850824589557, 3.332574671625389, 0, 7500, 8, 6, 20, 0]
  - [76, 10, 2.554707440447997, 3.845060087197841, 0, 7600, 7, 6, 20, 0]
  - [77, 10, 2.320962562760921, 3.6336170493731554, 0, 7700, 9, 6, 20, 0]
  - [78, 10, 2.368408487616355, 3.5322556456843266, 0, 7800, 9, 6, 20, 0]
  - [79, 10, 2.165730239797181, 3.6571956558361483, 0, 7900, 11, 6, 20, 0]
  - [80, 10, 2.3211318860229544, 3.4298501632503338, 0, 8000, 7, 6, 20, 0]
  - [81, 10, 2.830591382223062, 3.6088516214730473, 0, 8100, 9, 6, 20, 0]
  - [82, 10, 3.2198977353948446, 3.934172345543353, 0, 8200, 11, 6, 20, 0]
  - [83, 10, 3.149845472071809, 4.074341328230102, 0, 8300, 10, 6, 20.01, 0.01]
  - [84, 10, 2.6413137921219487, 3.820074149679348, 0, 8400, 3, 6, 20, 0]
  - [85, 10, 2.518755002590575, 3.6631294963835406, 0, 8500, 3, 6, 20, 0]
  - [86, 10, 1.9192379639902801, 3.2860106468659, 0, 8600, 7, 6, 20, 0]
  - [87, 10, 2.223131396243173, 3.275375679685107, 0, 8700, 10, 6, 20, 0]
  - [88, 10, 2.36211359653369, 3.4011350811596794, 0, 8800, 10, 6, 20, 0]
  - [89, 10, 2.177867694704132, 3.1836662045936004, 0, 8900, 6, 6, 20, 0]
  - [90, 10, 2.4437951230076593, 3.578972872971298, 0, 9000, 6, 6, 20, 0]
  - [91, 10, 1.9467819120870131, 3.352848039423558, 0, 9100, 6, 6, 20, 0]
  - [92, 10, 2.261100169310786, 3.4253689838032146, 0, 9200, 10, 6, 20, 0]
  - [93, 10, 2.4927484315727892, 3.4491527999599696, 0, 9300, 9, 6, 20, 0]
  - [94, 10, 2.6872705773396577, 3.8006468312621484, 0, 9400, 11, 6, 20, 0]
  - [95, 10, 2.724769344187337, 3.80430866784293, 0, 9500, 10, 6, 20, 0]
  - [96, 10, 2.554066645829629, 3.566710008187306, 0, 9600, 9, 6, 20, 0]
  - [97, 10, 3.289294373834041, 3.994170461292128, 0, 9700, 12, 6, 20, 0]
  - [98, 10, 3.048062822529241, 4.083104629278352, 0, 9800, 8, 6, 20, 0]
  - [99, 10, 3.8763474310108874, 4.181106685540182, 0, 9900, 8, 6, 20, 0]
# checksum fnv1a64 baf6528bfba0254a
